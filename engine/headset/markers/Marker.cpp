#include "headset/markers/Marker.h"

#include <Eigen/Geometry>
#include <cmath>
#include <set>

#include "headset/common/Error.h"

namespace plumb {

std::array<Vec3d, 4> markerCornersInCodeFrame(double sizeM) {
  return {Vec3d(0, 0, 0), Vec3d(sizeM, 0, 0), Vec3d(sizeM, sizeM, 0), Vec3d(0, sizeM, 0)};
}

std::array<Vec3d, 4> PackMarker::cornersBim() const {
  std::array<Vec3d, 4> out = markerCornersInCodeFrame(sizeM);
  for (Vec3d& c : out)
    c = T_bim_from_marker.topLeftCorner<3, 3>() * c + T_bim_from_marker.topRightCorner<3, 1>();
  return out;
}

Vec3d PackMarker::centreBim() const {
  return T_bim_from_marker.topLeftCorner<3, 3>() * Vec3d(sizeM / 2, sizeM / 2, 0) +
         T_bim_from_marker.topRightCorner<3, 1>();
}

Eigen::Matrix4d markerFrameOnSurface(const Vec3d& centre, const Vec3d& normal, double sizeM) {
  const Vec3d z = -normal.normalized();
  Vec3d down = -Vec3d::UnitZ() - (-Vec3d::UnitZ()).dot(z) * z;
  if (down.norm() < 1e-3) down = -Vec3d::UnitY() - (-Vec3d::UnitY()).dot(z) * z;  // flat
  const Vec3d y = down.normalized();
  const Vec3d x = y.cross(z);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = x;
  m.block<3, 1>(0, 1) = y;
  m.block<3, 1>(0, 2) = z;
  m.topRightCorner<3, 1>() = centre - (sizeM / 2) * x - (sizeM / 2) * y;
  return m;
}

void validateMarkers(const std::vector<PackMarker>& markers, std::size_t elementCount) {
  std::set<std::string> ids;
  for (const PackMarker& m : markers) {
    const auto fail = [&](const std::string& what) {
      throw Error(ErrorCode::InvalidArgument, {}, "marker '" + m.id + "': " + what);
    };
    if (m.id.empty()) fail("it has no id");
    if (!ids.insert(m.id).second) fail("the id is used twice");
    if (!(m.sizeM >= kMinMarkerSizeM) || m.sizeM > 2.0)
      fail("its size must be between 5 cm (the smallest a HoloLens detects) and 2 m");
    if (m.element >= elementCount) fail("it refers to an element that does not exist");
    const Eigen::Matrix3d r = m.T_bim_from_marker.topLeftCorner<3, 3>();
    if (!((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6) ||
        !(std::abs(r.determinant() - 1) < 1e-6) ||
        !m.T_bim_from_marker.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
      fail("its frame is not a rigid transform");
  }
}

}  // namespace plumb
