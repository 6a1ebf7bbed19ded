// The trend of a walk's registrations (DriftTrend.h): a drift that grows with the distance
// walked is followed between and ahead of noisy registrations better than by the last one.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "headset/registration/DriftTrend.h"

namespace plumb {
namespace {

/// T_bim_from_world of a world that slid 1 cm a metre along BIM +X and turned 0.02 degrees a
/// metre about the head at `head`, `walkedM` into the walk.
Eigen::Matrix4d drifted(double walkedM, const Eigen::Vector3d& head) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(0.02 * walkedM * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.topRightCorner<3, 1>() =
      head - pose.topLeftCorner<3, 3>() * head + Eigen::Vector3d(0.01 * walkedM, 0, 0);
  return pose;
}

double headError(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const Eigen::Vector3d& p) {
  return ((a - b) * p.homogeneous()).head<3>().norm();
}

TEST(DriftTrend, OneRegistrationIsItsOwnTrend) {
  const Eigen::Vector3d head(3, 1, 20);
  const std::vector<DriftSample> one{{4.0, drifted(4.0, head)}};
  EXPECT_TRUE(driftTrendAt(one, 9.0, head, true).isApprox(one[0].T_bim_from_world, 1e-12));
}

TEST(DriftTrend, FollowsTheDriftAheadOfNoisyRegistrations) {
  const Eigen::Vector3d head(3, 1, 20);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 0.01);
  double trendError = 0, lastError = 0;
  int queries = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<DriftSample> samples;
    for (double s = 0; s <= 20; s += 2) {
      Eigen::Matrix4d pose = drifted(s, head);
      pose.topRightCorner<3, 1>() += Eigen::Vector3d(noise(rng), noise(rng), 0);
      samples.push_back({s, pose});
    }
    // Two metres past the last registration, as the live pose is before the next.
    const Eigen::Matrix4d truth = drifted(22, head);
    trendError += headError(driftTrendAt(samples, 22, head, true), truth, head);
    lastError += headError(samples.back().T_bim_from_world, truth, head);
    ++queries;
  }
  EXPECT_LT(trendError / queries, 0.7 * lastError / queries);
}

TEST(DriftTrend, TheLivePoseUsesNoRegistrationAheadOfIt) {
  const Eigen::Vector3d head(0, 0, 0);
  std::vector<DriftSample> samples{{0, drifted(0, head)}, {2, drifted(2, head)}};
  Eigen::Matrix4d far = drifted(4, head);
  far(0, 3) += 1.0;  // a registration ahead, far off
  samples.push_back({4, far});
  EXPECT_LT(headError(driftTrendAt(samples, 2.5, head, true), drifted(2.5, head), head), 0.01);
  EXPECT_GT(headError(driftTrendAt(samples, 2.5, head, false), drifted(2.5, head), head), 0.05);
}

}  // namespace
}  // namespace plumb
