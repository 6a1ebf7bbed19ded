#pragma once
// Step 3 of METHOD.md section 1: reciprocal visibility between probes. Sight lines are sampled
// per probe (distance-stratified, mostly horizontal, snapped to the probe lattice) and tested
// with Embree occlusion queries in both directions: a pair is visible only when each probe
// sees the other.

#include <cstdint>
#include <vector>

#include "desktop/prep/ProbeField.h"

namespace plumb {

struct SightLine {
  std::uint32_t a;  ///< Index into the navigable probes, a < b.
  std::uint32_t b;
  bool visible;
};

struct VisibilityGraph {
  std::vector<SightLine> tested;  ///< Every distinct pair tested, sorted by (a, b).
  std::size_t visibleCount() const;
};

/// `navigable` lists the probe indices (into `field`) that take part.
VisibilityGraph sampleVisibility(const ProbeField& field,
                                 const std::vector<std::uint32_t>& navigable, const RayScene& scene,
                                 const PackParameters& parameters, const Progress& progress);

}  // namespace plumb
