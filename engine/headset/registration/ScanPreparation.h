#pragma once
// A headset scan made ready for registration: moved into its scan frame (levelled, Z up, its
// origin where the headset was; RegistrationFrames.h) and described at the pack's levels with
// the pack's own parameters, so that scan and model descriptors compare.

#include <cstdint>
#include <vector>

#include "headset/capture/ScanFusion.h"
#include "headset/common/WorkCount.h"
#include "headset/pack/Pack.h"
#include "headset/registration/FeatureCloud.h"
#include "headset/registration/RegistrationOptions.h"
#include "headset/registration/ScanStructure.h"

namespace plumb {

struct PreparedScan {
  FeatureCloud base, fine, coarse;  ///< In the scan frame.
  /// Where the headset was during the capture (the mean of the points' viewpoints), in the
  /// headset's world frame, and the scan frame it defines (scanFrameAt).
  Vec3d headsetWorld = Vec3d::Zero();
  Eigen::Matrix4d scanFromWorld = Eigen::Matrix4d::Identity();
  /// What the capture misses, in the wearer's terms (captureGuidance); empty when complete.
  std::string captureGuidance;
  PlanStructure structure;  ///< Of the fine level's normals: can the scan fix a pose in plan?
  std::size_t inputPoints = 0;
  double seconds = 0;
  WorkTally work;  ///< What preparing it did (WorkCount.h).
};

/// A fused capture, in the headset's world frame wherever its origin is. Its scan frame has its
/// origin at the mean viewpoint and its +Y along the first frame's gaze: it depends on the
/// capture alone. The fine level gets descriptors unless `options` has a pose prior (its local
/// search needs none); the coarse level only when `options` uses them (the reference coarse
/// stage), otherwise it serves for scoring alone.
PreparedScan prepareScan(const FusedScan& fused, const PackParameters& parameters,
                         const RegistrationOptions& options = {});

/// True when `options` run the reference coarse stage on the coarse level's own descriptors
/// (otherwise the coarse stage uses fine descriptors and the coarse level only for scoring).
/// The mean of `viewpoints` (where the headset was), in their frame; zero when empty.
Vec3d meanViewpoint(const std::vector<Vec3f>& viewpoints);

bool usesCoarseDescriptors(const RegistrationOptions& options);

/// The scan points that seek correspondences: with `options.edgeAware` the edge points
/// (surface variation above edgeTau) when there are at least options.minEdgePoints,
/// otherwise every point.
std::vector<std::uint32_t> correspondenceSources(const FeatureCloud& cloud,
                                                 const RegistrationOptions& options);

}  // namespace plumb
