#pragma once
// Twin rooms, decided from the model before and apart from any scan: two workspaces whose
// shells match under a rigid motion (the two units of a duplex, turned 180 degrees; the same
// office on every floor). A scan of one fits the other as well, so registration answers
// `ambiguous` and names every twin with its pose, unless a prior says which.
//
// Candidates are pairs of similar size (extents within sizeToleranceM, either way round in
// plan, and similar point counts); each is tried under the four quarter turns about the
// vertical, its bounding boxes' centres put together, refined by point-to-plane ICP on the
// fine level, and kept when each shell lies on the other (both ways): each point within the
// last ICP radius of the other's surface, along its normal, as a registered scan must lie on its
// room. Twins turned by other than a quarter turn are not found, and two workspaces in one
// place (a room the preparation split) are not twins.

#include <memory>
#include <vector>

#include "headset/geometry/PointCloud.h"
#include "headset/registration/RegistrationOptions.h"

namespace plumb {

struct WorkspaceIndex;

struct TwinPair {
  int a = -1, b = -1;                                    ///< a < b.
  Eigen::Matrix4f bFromA = Eigen::Matrix4f::Identity();  ///< Pack frame: a's shell onto b's.
  double fitness = 0;  ///< The lesser of the two shares (a on b, b on a).
};

struct TwinOptions {
  float sizeToleranceM = 0.3f;  ///< Extents (plan and height) may differ by this.
  double minCountRatio = 0.8;   ///< Fine point counts, the smaller over the larger.
  double minFitness = 0.85;     ///< Each shell's share on the other's surface.
  int samplePoints = 1500;      ///< Fine points per shell moved and scored (strided).
};

/// The twin pairs among `workspaces` (fine levels of voxel `fineVoxelM`; the pack's base voxel
/// `baseVoxelM` sets how tightly the shells must lie on each other: the last ICP radius).
std::vector<TwinPair> findTwins(const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                                float fineVoxelM, float baseVoxelM,
                                const RegistrationOptions& registration,
                                const TwinOptions& options = {});

/// The twins of `workspace` in `pairs`, each with the motion from `workspace`'s pack frame
/// onto the twin's.
struct Twin {
  int workspace = -1;
  Eigen::Matrix4f fromThis = Eigen::Matrix4f::Identity();
};
std::vector<Twin> twinsOf(const std::vector<TwinPair>& pairs, int workspace);

}  // namespace plumb
