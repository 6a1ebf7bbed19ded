#include "desktop/prep/ShellSampler.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <limits>

#include "desktop/prep/SphereDirections.h"

namespace plumb {

ShellSamples sampleShell(const RayScene& scene, const std::vector<Vec3f>& probes,
                         const std::vector<std::uint64_t>& probeSeeds,
                         const PackParameters& parameters) {
  const int rays = std::max(1, parameters.rays);
  const std::vector<Vec3f> lattice = fibonacciSphere(rays);
  const float maxRange = parameters.maxRangeM > 0 ? float(parameters.maxRangeM)
                                                  : std::numeric_limits<float>::infinity();
  const std::size_t n = probes.size();
  std::vector<RayHit> hits(n * std::size_t(rays));
  std::vector<Vec3f> directions(n * std::size_t(rays));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4), [&](const auto& range) {
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      const Eigen::Matrix3f rotation = randomRotation(probeSeeds[p]);
      for (int r = 0; r < rays; ++r) {
        const std::size_t k = p * std::size_t(rays) + std::size_t(r);
        directions[k] = rotation * lattice[std::size_t(r)];
        hits[k] = scene.intersect(probes[p], directions[k], maxRange);
      }
    }
  });
  ShellSamples out;
  for (std::size_t p = 0; p < n; ++p) {
    for (int r = 0; r < rays; ++r) {
      const std::size_t k = p * std::size_t(rays) + std::size_t(r);
      const RayHit& hit = hits[k];
      if (!hit.hit() || !hit.frontFace(directions[k])) continue;
      out.points.push_back(probes[p] + hit.distance * directions[k]);
      out.triangles.push_back(hit.triangle);
      out.probes.push_back(std::uint32_t(p));
    }
  }
  return out;
}

}  // namespace plumb
