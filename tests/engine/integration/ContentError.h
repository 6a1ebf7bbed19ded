#pragma once
// How far content lands from where it should when a pose estimate stands in for the truth:
// the measure of the fallback-registration trials (METHOD.md's user study walked 10 m on).

#include <cmath>

#include "headset/geometry/PointCloud.h"

namespace plumb::test {

struct ContentError {
  double lateral = 0, vertical = 0;  ///< Metres: the horizontal and vertical parts.
};

/// Where content `leverM` from `standing` along `along` (BIM frame) lands with `estimate`
/// (T_bim_from_world) instead of `truth`, after `drift` moved the world (identity: none).
inline ContentError contentError(const Eigen::Matrix4d& estimate, const Eigen::Matrix4d& truth,
                                 const Vec3d& standing, const Vec3d& along, double leverM,
                                 const Eigen::Matrix4d& drift = Eigen::Matrix4d::Identity()) {
  const Vec3d target = standing + leverM * along;
  const Vec3d placed = (drift * estimate * truth.inverse() * target.homogeneous()).head<3>();
  const Vec3d off = placed - target;
  return {off.head<2>().norm(), std::abs(off.z())};
}

}  // namespace plumb::test
