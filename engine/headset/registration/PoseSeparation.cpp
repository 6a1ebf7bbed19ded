#include "headset/registration/PoseSeparation.h"

namespace plumb {

bool distinctPoses(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b,
                   const PoseSeparation& separation, const Vec3f& at) {
  const Eigen::Matrix3f ra = a.topLeftCorner<3, 3>(), rb = b.topLeftCorner<3, 3>();
  const Vec3f shift = (rb * at + b.topRightCorner<3, 1>()) - (ra * at + a.topRightCorner<3, 1>());
  if (shift.norm() > separation.translationM) return true;
  return Eigen::AngleAxisf(Eigen::Matrix3f(ra.transpose() * rb)).angle() > separation.rotationRad;
}

}  // namespace plumb
