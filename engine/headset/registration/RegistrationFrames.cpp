#include "headset/registration/RegistrationFrames.h"

namespace plumb {

Eigen::Matrix4f levelFromWorld() {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return m;
}

Eigen::Matrix4f packFromLevelled(const Eigen::Matrix4d& T_bim_from_world, const Vec3d& packOrigin) {
  Eigen::Matrix4d packFromBim = Eigen::Matrix4d::Identity();
  packFromBim.topRightCorner<3, 1>() = -packOrigin;
  return (packFromBim * T_bim_from_world * levelFromWorld().cast<double>().inverse()).cast<float>();
}

Eigen::Matrix4d bimFromWorld(const Eigen::Matrix4f& packFromLevelled, const Vec3d& packOrigin) {
  Eigen::Matrix4d bimFromPack = Eigen::Matrix4d::Identity();
  bimFromPack.topRightCorner<3, 1>() = packOrigin;
  return bimFromPack * packFromLevelled.cast<double>() * levelFromWorld().cast<double>();
}

}  // namespace plumb
