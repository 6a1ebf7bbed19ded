#pragma once
// Registration near a pose prior (RegistrationPrior::pose: a walk's last pose moved by the
// headset's tracking since, a marker, a pose set by hand): a local search, with no descriptors
// and no RANSAC. Starts on a grid around the expected place, turned either way by the prior's
// heading, are screened in the workspaces near it; the best, and the distinct ones that could
// tie with it, are refined by ICP and settled as the kidnapped search's are. Internal to
// registration; RegistrationModel::registerScan runs it instead of the searches when the prior has
// a pose.

#include <vector>

#include "headset/pack/Pack.h"
#include "headset/registration/PoseRefiner.h"
#include "headset/registration/RefinementStages.h"

namespace plumb {

/// The workspaces `prior` allows whose bounds, grown by `radiusM`, hold `place` (pack frame).
std::vector<int> workspacesNear(const Pack& pack, const Vec3f& place, float radiusM,
                                const RegistrationPrior& prior);

/// The starts around `expected` (scan -> pack frame): it moved on a grid of `stepM` within
/// `radiusM` of where it puts `sensor`, and turned about there by 0 and +-headingDeg.
std::vector<Eigen::Matrix4f> priorStarts(const Eigen::Matrix4f& expected, const Vec3f& sensor,
                                         const PosePrior& prior, float stepM);

struct PriorSearchResult {
  std::vector<int> workspaces;  ///< Searched (near the expected place); empty: none was.
  SettledPoses settled;
  /// How far the best pose puts the headset from the expected place, and how far it turns it.
  float movedM = 0;
  float turnedDeg = 0;
};

/// The local search from `expected` (scan -> pack frame, from options.prior.pose) with
/// `refiner`'s scan, in the workspaces near the expected place: the best screened start
/// refined, then the distinct starts that could tie with it (RegistrationOptions::
/// priorStarts); the best polished, the best distinct other its runner-up.
PriorSearchResult searchNearPrior(const Eigen::Matrix4f& expected, const Pack& pack,
                                  PoseRefiner& refiner, const RegistrationOptions& options);

}  // namespace plumb
