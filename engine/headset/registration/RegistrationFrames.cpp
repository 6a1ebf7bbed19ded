#include "headset/registration/RegistrationFrames.h"

#include <cmath>

#include <Eigen/Geometry>

namespace plumb {

Eigen::Matrix4f levelFromWorld() {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return m;
}

Eigen::Matrix4d scanFrameAt(const Vec3d& headsetWorld, double gazeHeadingDeg) {
  Eigen::Matrix4d facing = Eigen::Matrix4d::Identity();  // the first gaze turned to world -Z
  facing.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(-gazeHeadingDeg * M_PI / 180.0, Vec3d::UnitY()).toRotationMatrix();
  facing.topRightCorner<3, 1>() = -(facing.topLeftCorner<3, 3>() * headsetWorld);
  return levelFromWorld().cast<double>() * facing;
}

Eigen::Matrix4f packFromScan(const Eigen::Matrix4d& T_bim_from_world, const Vec3d& packOrigin,
                             const Eigen::Matrix4d& scanFromWorld) {
  Eigen::Matrix4d packFromBim = Eigen::Matrix4d::Identity();
  packFromBim.topRightCorner<3, 1>() = -packOrigin;
  return (packFromBim * T_bim_from_world * scanFromWorld.inverse()).cast<float>();
}

Eigen::Matrix4d bimFromWorld(const Eigen::Matrix4f& packFromScan, const Vec3d& packOrigin,
                             const Eigen::Matrix4d& scanFromWorld) {
  Eigen::Matrix4d bimFromPack = Eigen::Matrix4d::Identity();
  bimFromPack.topRightCorner<3, 1>() = packOrigin;
  return bimFromPack * packFromScan.cast<double>() * scanFromWorld;
}

Eigen::Matrix4f turnAbout(const Vec3f& centre, float yawRad) {
  Eigen::Matrix4f turn = Eigen::Matrix4f::Identity();
  turn.topLeftCorner<3, 3>() = Eigen::AngleAxisf(yawRad, Vec3f::UnitZ()).toRotationMatrix();
  turn.topRightCorner<3, 1>() = centre - turn.topLeftCorner<3, 3>() * centre;
  return turn;
}

Eigen::Matrix4d turnedAndMoved(const Eigen::Matrix4d& T_bim_from_world, const Vec3d& placeBim,
                               double yawRad, const Vec3d& shiftBim) {
  Eigen::Matrix4d change = Eigen::Matrix4d::Identity();
  change.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yawRad, Vec3d::UnitZ()).toRotationMatrix();
  change.topRightCorner<3, 1>() = placeBim - change.topLeftCorner<3, 3>() * placeBim + shiftBim;
  return change * T_bim_from_world;
}

PoseError poseError(const Eigen::Matrix4d& estimate, const Eigen::Matrix4d& truth,
                    const Vec3d& headsetWorld) {
  PoseError e;
  const Eigen::Vector4d at = headsetWorld.homogeneous();
  e.translationM = (estimate * at - truth * at).head<3>().norm();
  const Eigen::Matrix3d delta =
      estimate.topLeftCorner<3, 3>() * truth.topLeftCorner<3, 3>().transpose();
  e.rotationDeg = Eigen::AngleAxisd(delta).angle() * 180.0 / M_PI;
  return e;
}

}  // namespace plumb
