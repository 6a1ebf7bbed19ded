#pragma once
// The frames registration moves between (docs/FRAMES.md): the headset's WinRT world (Y up), the
// scan frame registration works in (the world levelled to Z up, with its origin where the
// headset was during the capture), the pack frame (the BIM frame shifted by the pack's origin)
// and the BIM frame.
//
// The scan frame does not depend on where the world origin is: a HoloLens world origin is where
// the app started, which may be tens of metres away and turned, and registration must give the
// same answer wherever it is.

#include "headset/geometry/PointCloud.h"

namespace plumb {

/// The rotation taking a WinRT world frame (Y up) to a Z-up frame: (x, y, z) -> (x, -z, y).
Eigen::Matrix4f levelFromWorld();

/// The scan frame of a capture whose headset was at `headsetWorld` (world frame) and first
/// looked along `gazeHeadingDeg` (about world +Y from -Z, as ScanFusion measures it): levelled
/// by levelFromWorld, its origin at `headsetWorld`, that first gaze along its +Y.
Eigen::Matrix4d scanFrameAt(const Vec3d& headsetWorld, double gazeHeadingDeg);

/// The pose registration works in (scan frame -> pack frame, relative to the pack's origin)
/// from T_bim_from_world, and back; `scanFromWorld` is the capture's scan frame.
Eigen::Matrix4f packFromScan(const Eigen::Matrix4d& T_bim_from_world, const Vec3d& packOrigin,
                             const Eigen::Matrix4d& scanFromWorld);
Eigen::Matrix4d bimFromWorld(const Eigen::Matrix4f& packFromScan, const Vec3d& packOrigin,
                             const Eigen::Matrix4d& scanFromWorld);

/// The turn by `yawRad` about the vertical through `centre`, in a Z-up frame (scan or pack).
Eigen::Matrix4f turnAbout(const Vec3f& centre, float yawRad);

/// `T_bim_from_world` turned by `yawRad` about the vertical through `placeBim` (BIM frame, Z
/// up), then moved by `shiftBim`: the pose that drifted tracking, or a prior off by that much,
/// gives.
Eigen::Matrix4d turnedAndMoved(const Eigen::Matrix4d& T_bim_from_world, const Vec3d& placeBim,
                               double yawRad, const Vec3d& shiftBim);

/// How far one pose (T_bim_from_world) is from another.
struct PoseError {
  double translationM = 0;  ///< Where the headset was (not at the world origin).
  double rotationDeg = 0;
};

/// The error of `estimate` against `truth` (both T_bim_from_world), its translation measured at
/// `headsetWorld`: where the headset was, in the world frame (PreparedScan::headsetWorld). At
/// the world origin, which may be 30 m away, a tenth of a degree alone would be 5 cm.
PoseError poseError(const Eigen::Matrix4d& estimate, const Eigen::Matrix4d& truth,
                    const Vec3d& headsetWorld);

}  // namespace plumb
