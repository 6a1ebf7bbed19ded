#pragma once
// A headset scan made ready for registration: levelled (Z up) and described at the pack's
// levels with the pack's own parameters, so that scan and model descriptors compare.

#include <cstdint>
#include <vector>

#include "headset/pack/Pack.h"
#include "headset/registration/FeatureCloud.h"
#include "headset/registration/RegistrationOptions.h"

namespace plumb {

struct PreparedScan {
  FeatureCloud base, fine, coarse;  ///< In the levelled scan frame (see levelFromWorld).
  std::size_t inputPoints = 0;
  double seconds = 0;
};

/// `points` and `viewpoints` (the sensor position that saw each point) in the headset's world
/// frame. The coarse level gets descriptors only when `options` uses them (the reference coarse
/// stage); otherwise it serves for scoring alone.
PreparedScan prepareScan(const std::vector<Vec3f>& points, const std::vector<Vec3f>& viewpoints,
                         const PackParameters& parameters, const RegistrationOptions& options = {});

/// True when `options` run the reference coarse stage on the coarse level's own descriptors
/// (otherwise the coarse stage uses fine descriptors and the coarse level only for scoring).
bool usesCoarseDescriptors(const RegistrationOptions& options);

/// The scan points that seek correspondences: with `options.edgeAware` the edge points
/// (surface variation above edgeTau) when there are at least options.minEdgePoints,
/// otherwise every point.
std::vector<std::uint32_t> correspondenceSources(const FeatureCloud& cloud,
                                                 const RegistrationOptions& options);

}  // namespace plumb
