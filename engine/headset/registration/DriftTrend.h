#pragma once
// How the headset's world drifts against the building along a walk, from the registrations so
// far: each gives T_bim_from_world at a distance walked, and tracking's drift grows smoothly
// with the distance (a scale error, a heading bias), so nearby registrations lie on a line.
// Fitting that line, weighted to the nearer ones, gives the pose between and beyond them with
// less noise than any one registration.
//
// A pose is taken as a turn about the vertical (heading) and the place in the building of a
// pivot (the head where the pose is wanted), so that a small turn does not move the fit's
// translation by its lever arm to the world origin. Roll and pitch are the nearest
// registration's: tracking keeps gravity.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace plumb {

struct DriftSample {
  double walkedM = 0;
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
};

struct DriftTrendOptions {
  double spanM = 12.0;  ///< Registrations within this distance of the query are fitted.
  /// The slope's prior: as a registration this far along saying there is no drift, so that a
  /// slope needs several registrations to show.
  double slopePriorM = 1.5;
};

/// The pose at `walkedM` from `samples` (in walking order) within the span: before `walkedM`
/// only when `causal` (the live pose, ahead of the registrations), on both sides otherwise
/// (review). `pivotWorld` is the head's place the fit turns about. With no sample in the span,
/// the nearest sample's pose.
Eigen::Matrix4d driftTrendAt(const std::vector<DriftSample>& samples, double walkedM,
                             const Eigen::Vector3d& pivotWorld, bool causal,
                             const DriftTrendOptions& options = {});

}  // namespace plumb
