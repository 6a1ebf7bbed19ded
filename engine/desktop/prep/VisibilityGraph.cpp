#include "desktop/prep/VisibilityGraph.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "desktop/prep/SphereDirections.h"

namespace plumb {
namespace {

std::uint64_t latticeKey(const Eigen::Vector3i& v) {
  return (std::uint64_t(std::uint32_t(v.x()) & 0x1FFFFF) << 42) |
         (std::uint64_t(std::uint32_t(v.y()) & 0x1FFFFF) << 21) |
         std::uint64_t(std::uint32_t(v.z()) & 0x1FFFFF);
}

/// Adds the rays it casts (one or two) to `rays`.
bool seesBothWays(const RayScene& scene, const Vec3f& p, const Vec3f& q, std::uint64_t& rays) {
  const Vec3f d = q - p;
  const float length = d.norm();
  const Vec3f dir = d / length;
  ++rays;
  if (scene.occluded(p, dir, length)) return false;
  ++rays;
  return !scene.occluded(q, -dir, length);
}

}  // namespace

std::size_t VisibilityGraph::visibleCount() const {
  std::size_t n = 0;
  for (const SightLine& s : tested) n += s.visible ? 1 : 0;
  return n;
}

VisibilityGraph sampleVisibility(const ProbeField& field,
                                 const std::vector<std::uint32_t>& navigable, const RayScene& scene,
                                 const PackParameters& parameters, const Progress& progress) {
  std::unordered_map<std::uint64_t, std::uint32_t> byLattice;
  byLattice.reserve(navigable.size() * 2);
  for (std::uint32_t i = 0; i < navigable.size(); ++i)
    byLattice.emplace(latticeKey(field.lattice[navigable[i]]), i);

  const int perProbe = std::max(1, parameters.visibilityPairsPerProbe);
  const double minRange = parameters.probeM;
  const double maxRange = std::max(parameters.visibilityRadiusM, 2 * parameters.probeM);
  const double logSpan = std::log(maxRange / minRange);
  const double verticalSpan = 2.0;  // metres up or down: sight lines stay within a storey
  std::vector<std::vector<std::uint32_t>> targets(navigable.size());
  for (std::uint32_t i = 0; i < navigable.size(); ++i) {
    const Eigen::Vector3i& from = field.lattice[navigable[i]];
    for (int k = 0; k < perProbe; ++k) {
      const std::uint64_t s =
          mixSeed(parameters.seed ^ (std::uint64_t(i) << 20) ^ std::uint64_t(k));
      // Distance strata: log-uniform within the k-th of `perProbe` equal slices.
      const double u = (k + unitFromBits(mixSeed(s))) / perProbe;
      const double distance = minRange * std::exp(u * logSpan);
      const double angle = 2 * M_PI * unitFromBits(mixSeed(s + 1));
      const double dz = verticalSpan * (2 * unitFromBits(mixSeed(s + 2)) - 1);
      const Eigen::Vector3d offset(distance * std::cos(angle), distance * std::sin(angle), dz);
      const Eigen::Vector3i to =
          from + (offset / parameters.probeM).array().round().cast<int>().matrix();
      const auto it = byLattice.find(latticeKey(to));
      if (it == byLattice.end() || it->second == i) continue;
      targets[i].push_back(it->second);
    }
  }
  VisibilityGraph graph;
  for (std::uint32_t i = 0; i < navigable.size(); ++i) {
    for (std::uint32_t j : targets[i])
      graph.tested.push_back({std::min(i, j), std::max(i, j), false});
  }
  std::sort(graph.tested.begin(), graph.tested.end(), [](const SightLine& x, const SightLine& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  graph.tested.erase(
      std::unique(graph.tested.begin(), graph.tested.end(),
                  [](const SightLine& x, const SightLine& y) { return x.a == y.a && x.b == y.b; }),
      graph.tested.end());
  const std::size_t n = graph.tested.size();
  const std::size_t chunk = 1 << 16;
  for (std::size_t begin = 0; begin < n; begin += chunk) {
    progress.update("testing visibility", double(begin) / double(std::max<std::size_t>(n, 1)));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, std::min(n, begin + chunk), 256),
                      [&](const auto& range) {
                        std::uint64_t rays = 0;
                        for (std::size_t e = range.begin(); e != range.end(); ++e) {
                          SightLine& s = graph.tested[e];
                          s.visible = seesBothWays(scene, field.positions[navigable[s.a]],
                                                   field.positions[navigable[s.b]], rays);
                        }
                        scene.countRays(rays);
                      });
  }
  return graph;
}

}  // namespace plumb
