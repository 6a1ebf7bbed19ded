#include "headset/registration/DriftTrend.h"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace plumb {
namespace {

/// The heading of `rotation` against `reference`, about BIM +Z.
double headingOf(const Eigen::Matrix3d& rotation, const Eigen::Matrix3d& reference) {
  const Eigen::Matrix3d d = rotation * reference.transpose();
  return std::atan2(d(1, 0), d(0, 0));
}

}  // namespace

Eigen::Matrix4d driftTrendAt(const std::vector<DriftSample>& samples, double walkedM,
                             const Eigen::Vector3d& pivotWorld, bool causal,
                             const DriftTrendOptions& o) {
  if (samples.empty()) return Eigen::Matrix4d::Identity();
  // The nearest sample: the fit's reference (its roll and pitch are kept).
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const bool allowed = !causal || samples[k].walkedM <= walkedM + 1e-9;
    if (allowed &&
        std::fabs(samples[k].walkedM - walkedM) < std::fabs(samples[nearest].walkedM - walkedM))
      nearest = k;
  }
  const Eigen::Matrix4d& ref = samples[nearest].T_bim_from_world;
  const Eigen::Matrix3d refR = ref.topLeftCorner<3, 3>();
  // Weighted least squares of value = a + b (walked - walkedM) for heading and the pivot's place,
  // with the prior b = 0 of weight 1 at slopePriorM.
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  normal(1, 1) = o.slopePriorM * o.slopePriorM;
  Eigen::Matrix<double, 2, 4> rhs = Eigen::Matrix<double, 2, 4>::Zero();
  int used = 0;
  for (const DriftSample& s : samples) {
    const double d = s.walkedM - walkedM;
    if (std::fabs(d) > o.spanM || (causal && d > 1e-9)) continue;
    const double w = 1.0 - std::fabs(d) / (o.spanM + 1e-9) * 0.5;  // nearer weigh more
    Eigen::Vector4d value;
    value(0) = headingOf(s.T_bim_from_world.topLeftCorner<3, 3>(), refR);
    value.tail<3>() = (s.T_bim_from_world * pivotWorld.homogeneous()).head<3>();
    const Eigen::Vector2d x(1.0, d);
    normal += w * x * x.transpose();
    rhs += w * x * value.transpose();
    ++used;
  }
  if (used == 0) return ref;
  const Eigen::Matrix<double, 2, 4> fit = normal.ldlt().solve(rhs);
  const Eigen::Vector4d at = fit.row(0).transpose();
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(at(0), Eigen::Vector3d::UnitZ()) * refR;
  pose.topRightCorner<3, 1>() = at.tail<3>() - pose.topLeftCorner<3, 3>() * pivotWorld;
  return pose;
}

}  // namespace plumb
