#include "desktop/sim/SweepTrajectory.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>

namespace plumb {

std::vector<HeadPose> sweepTrajectory(const SweepOptions& o, std::uint64_t seed) {
  const int frames = std::max(1, int(std::lround(o.durationS * o.frameRateHz)));
  const double dt = 1.0 / o.frameRateHz;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double deg = M_PI / 180.0;
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();
  double driftYaw = 0;
  std::vector<HeadPose> out;
  out.reserve(std::size_t(frames));
  for (int f = 0; f < frames; ++f) {
    const double s = double(f) / frames;  // capture fraction
    const double yaw = o.turnDeg * deg * s;
    const double nod = 0.5 * (1 - std::cos(2 * M_PI * o.nodsPerTurn * s));  // 0 level .. 1 down
    const double pitch = (o.pitchUpDeg - nod * (o.pitchDownDeg + o.pitchUpDeg)) * deg;
    const Eigen::Vector3d sway =
        s * o.walkM + Eigen::Vector3d(o.walkRadiusM * std::sin(2 * M_PI * s),
                                      0.02 * std::sin(6 * M_PI * s),
                                      o.walkRadiusM * (1 - std::cos(2 * M_PI * s)));
    HeadPose pose;
    pose.timeS = f * dt;
    pose.truth.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
    pose.truth.topRightCorner<3, 1>() = sway;
    if (f > 0) {
      for (int k = 0; k < 3; ++k) drift[k] += o.driftMPerSqrtS * std::sqrt(dt) * gauss(rng);
      driftYaw += o.driftDegPerSqrtS * deg * std::sqrt(dt) * gauss(rng);
    }
    Eigen::Matrix4d error = Eigen::Matrix4d::Identity();
    error.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(driftYaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
    error.topRightCorner<3, 1>() = drift;
    pose.reported = error * pose.truth;
    out.push_back(pose);
  }
  return out;
}

}  // namespace plumb
