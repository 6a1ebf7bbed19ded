#include "desktop/prep/ShellSampler.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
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
  // Probes go in blocks: the block's hits are cast in parallel, then its first hits appended in
  // probe and ray order, so the output is the same whatever the thread count.
  const auto perProbe = std::size_t(rays);
  const std::size_t kBlock = std::max<std::size_t>(1, (std::size_t(1) << 20) / perProbe);
  std::vector<Vec3f> points(kBlock * perProbe);
  std::vector<std::uint32_t> triangles(kBlock * perProbe);
  std::vector<std::uint32_t> firstHits(kBlock);
  ShellSamples out;
  out.points.reserve(n * perProbe);
  out.triangles.reserve(n * perProbe);
  out.probes.reserve(n * perProbe);
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t end = std::min(n, begin + kBlock);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 4), [&](const auto& range) {
      for (std::size_t p = range.begin(); p != range.end(); ++p) {
        const Eigen::Matrix3f rotation = randomRotation(probeSeeds[p]);
        const std::size_t slot = (p - begin) * perProbe;
        std::uint32_t kept = 0;
        for (std::size_t r = 0; r < perProbe; ++r) {
          const Vec3f direction = rotation * lattice[r];
          const RayHit hit = scene.intersect(probes[p], direction, maxRange);
          if (!hit.hit()) continue;
          points[slot + kept] = probes[p] + hit.distance * direction;
          triangles[slot + kept] = hit.triangle;
          ++kept;
        }
        firstHits[p - begin] = kept;
      }
    });
    scene.countRays((end - begin) * perProbe);
    std::vector<std::size_t> offset(end - begin + 1, out.points.size());
    for (std::size_t p = begin; p < end; ++p)
      offset[p - begin + 1] = offset[p - begin] + firstHits[p - begin];
    out.points.resize(offset.back());
    out.triangles.resize(offset.back());
    out.probes.resize(offset.back());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 16), [&](const auto& range) {
      for (std::size_t p = range.begin(); p != range.end(); ++p) {
        const std::size_t slot = (p - begin) * perProbe, at = offset[p - begin];
        const std::size_t kept = firstHits[p - begin];
        std::copy_n(points.begin() + slot, kept, out.points.begin() + at);
        std::copy_n(triangles.begin() + slot, kept, out.triangles.begin() + at);
        std::fill_n(out.probes.begin() + at, kept, std::uint32_t(p));
      }
    });
  }
  return out;
}

}  // namespace plumb
