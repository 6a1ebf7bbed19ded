#pragma once
// The head trajectory of a registration sweep: a 360-degree turn from a standing position with
// the head nodding between looking down and level, and small walking motion. Poses are in a
// WinRT world frame (Y up, right-handed, metres) whose origin is the first head position; the
// rig frame is the head's (+x right, +y up, +z backward, WinRT convention).
//
// The device reports its poses through visual-inertial odometry, which drifts: `reported`
// accumulates a random walk in position and heading over the sweep, while `truth` is where the
// head really was. Frame 0 has no drift.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace plumb {

struct SweepOptions {
  double durationS = 12.0;         ///< One full turn.
  double frameRateHz = 5.0;        ///< Long Throw rate.
  double pitchDownDeg = 35.0;      ///< Lowest gaze, below the horizon.
  double pitchUpDeg = 5.0;         ///< Highest gaze, above the horizon.
  double nodsPerTurn = 3.0;        ///< Pitch cycles during the turn.
  double walkRadiusM = 0.15;       ///< Sway of the head around the standing point.
  double driftMPerSqrtS = 0.002;   ///< Position random walk (VIO drift), metres / sqrt(second).
  double driftDegPerSqrtS = 0.03;  ///< Heading random walk, degrees / sqrt(second).
};

struct HeadPose {
  double timeS = 0;
  Eigen::Matrix4d truth = Eigen::Matrix4d::Identity();     ///< rig -> world, true.
  Eigen::Matrix4d reported = Eigen::Matrix4d::Identity();  ///< rig -> world, with drift.
};

std::vector<HeadPose> sweepTrajectory(const SweepOptions& options, std::uint64_t seed);

}  // namespace plumb
