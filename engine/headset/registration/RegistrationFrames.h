#pragma once
// The frames registration moves between (docs/FRAMES.md): the headset's WinRT world (Y up), the
// levelled scan frame registration works in (the same points, Z up), the pack frame (the BIM
// frame shifted by the pack's origin) and the BIM frame.

#include "headset/geometry/PointCloud.h"

namespace plumb {

/// The rotation taking a WinRT world frame (Y up) to a Z-up frame: (x, y, z) -> (x, -z, y).
Eigen::Matrix4f levelFromWorld();

/// The pose registration works in (levelled scan -> pack frame, relative to the pack's
/// origin) from T_bim_from_world, and back.
Eigen::Matrix4f packFromLevelled(const Eigen::Matrix4d& T_bim_from_world, const Vec3d& packOrigin);
Eigen::Matrix4d bimFromWorld(const Eigen::Matrix4f& packFromLevelled, const Vec3d& packOrigin);

}  // namespace plumb
