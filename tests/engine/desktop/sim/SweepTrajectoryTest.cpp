// The simulator's head trajectory (SweepTrajectory.h) does what a wearer does and what the
// device reports: the turn asked for, the gaze between looking down and level, a walk that ends
// where asked, the world origin at the first head position, and odometry drift that starts at
// zero and grows as a random walk.

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "desktop/sim/SweepTrajectory.h"

namespace plumb {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The head's gaze (rig -z) in the world.
Eigen::Vector3d gaze(const Eigen::Matrix4d& rigToWorld) {
  return -rigToWorld.block<3, 1>(0, 2);
}

double headingDeg(const Eigen::Vector3d& g) {
  return std::atan2(-g.x(), -g.z()) / kDeg;
}
double elevationDeg(const Eigen::Vector3d& g) {
  return std::atan2(g.y(), std::hypot(g.x(), g.z())) / kDeg;
}

TEST(SweepTrajectory, FramesAtTheRateFromTheFirstHeadPosition) {
  SweepOptions o;
  o.durationS = 10;
  o.frameRateHz = 3;
  const std::vector<HeadPose> poses = sweepTrajectory(o, 1);
  ASSERT_EQ(poses.size(), 30u);
  for (std::size_t i = 0; i < poses.size(); ++i) EXPECT_NEAR(poses[i].timeS, i / 3.0, 1e-12);
  EXPECT_LT(poses[0].truth.block(0, 3, 3, 1).norm(), 1e-12);  // the world origin
  EXPECT_EQ(poses[0].reported, poses[0].truth);               // no drift yet
  EXPECT_NEAR(headingDeg(gaze(poses[0].truth)), 0.0, 1e-9);   // looking along -Z
}

TEST(SweepTrajectory, TurnsAsFarAsAskedWithTheGazeBetweenDownAndLevel) {
  for (double turn : {360.0, 180.0, 90.0}) {
    SCOPED_TRACE(turn);
    SweepOptions o;
    o.turnDeg = turn;
    o.pitchDownDeg = 50;
    o.pitchUpDeg = 5;
    const std::vector<HeadPose> poses = sweepTrajectory(o, 2);
    double unwrapped = 0, previous = 0, lowest = 90, highest = -90;
    for (const HeadPose& p : poses) {
      const Eigen::Vector3d g = gaze(p.truth);
      double step = headingDeg(g) - previous;
      step -= 360.0 * std::round(step / 360.0);
      EXPECT_GE(step, 0.0);  // always to the left, never back
      unwrapped += step;
      previous = headingDeg(g);
      lowest = std::min(lowest, elevationDeg(g));
      highest = std::max(highest, elevationDeg(g));
    }
    const double last = turn * (1.0 - 1.0 / double(poses.size()));
    EXPECT_NEAR(unwrapped, last, 1e-6);
    EXPECT_GE(lowest, -50.0 - 1e-9);
    EXPECT_LE(highest, 5.0 + 1e-9);
    EXPECT_LT(lowest, -48.0);  // the wearer does look down
    EXPECT_GT(highest, 4.0);
  }
}

TEST(SweepTrajectory, AWalkEndsWhereAskedAndStandingStaysNearTheStart) {
  SweepOptions walk;
  walk.walkM = Eigen::Vector3d(2.0, 0.0, -1.5);
  const std::vector<HeadPose> walked = sweepTrajectory(walk, 3);
  const Eigen::Vector3d end = walked.back().truth.block(0, 3, 3, 1);
  const double share = 1.0 - 1.0 / double(walked.size());
  EXPECT_LT((end - share * walk.walkM).norm(), 2 * walk.walkRadiusM + 0.02);
  const std::vector<HeadPose> stood = sweepTrajectory(SweepOptions{}, 3);
  for (const HeadPose& p : stood)
    EXPECT_LT(p.truth.block(0, 3, 3, 1).norm(), 2 * SweepOptions{}.walkRadiusM + 0.03);
}

TEST(SweepTrajectory, DriftIsARandomWalkOfTheRateAsked) {
  SweepOptions o;
  o.durationS = 16;
  o.driftMPerSqrtS = 0.01;
  o.driftDegPerSqrtS = 0.1;
  // Over many captures, the end's error has the spread of a random walk: rate x sqrt(time).
  double squaredM = 0, squaredDeg = 0;
  constexpr int kCaptures = 400;
  for (int seed = 0; seed < kCaptures; ++seed) {
    const std::vector<HeadPose> poses = sweepTrajectory(o, std::uint64_t(seed));
    const Eigen::Matrix4d error = poses.back().reported * poses.back().truth.inverse();
    squaredM += error.block(0, 3, 3, 1).squaredNorm() / 3.0;  // per axis
    const Eigen::Vector3d turned = error.topLeftCorner<3, 3>() * Eigen::Vector3d(0, 0, -1);
    squaredDeg += std::pow(headingDeg(turned), 2);
  }
  // Drift accumulates over the steps between the first frame and the last.
  const double t = double(std::lround(o.durationS * o.frameRateHz) - 1) / o.frameRateHz;
  EXPECT_NEAR(std::sqrt(squaredM / kCaptures), o.driftMPerSqrtS * std::sqrt(t),
              0.1 * o.driftMPerSqrtS * std::sqrt(t));
  EXPECT_NEAR(std::sqrt(squaredDeg / kCaptures), o.driftDegPerSqrtS * std::sqrt(t),
              0.12 * o.driftDegPerSqrtS * std::sqrt(t));
  // Without drift the device reports the truth.
  o.driftMPerSqrtS = o.driftDegPerSqrtS = 0;
  for (const HeadPose& p : sweepTrajectory(o, 5)) EXPECT_EQ(p.reported, p.truth);
}

TEST(SweepTrajectory, TheSameSeedGivesTheSameCapture) {
  const std::vector<HeadPose> a = sweepTrajectory(SweepOptions{}, 11);
  const std::vector<HeadPose> b = sweepTrajectory(SweepOptions{}, 11);
  const std::vector<HeadPose> c = sweepTrajectory(SweepOptions{}, 12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].reported, b[i].reported);
  EXPECT_NE(a.back().reported, c.back().reported);
}

}  // namespace
}  // namespace plumb
