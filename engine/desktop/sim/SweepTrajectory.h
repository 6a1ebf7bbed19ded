#pragma once
// The head trajectory of a registration capture: a turn (a whole one by default, or part of one)
// from a standing position or along a short walk, with the head nodding between looking down
// and level, and a small sway. Poses are in a WinRT world frame (Y up, right-handed, metres)
// whose origin is the first head position (the simulator then moves it to where the app
// started); the rig frame is the head's (+x right, +y up, +z backward, WinRT convention).
//
// The device reports its poses through visual-inertial odometry, which drifts: `reported`
// accumulates a random walk in position and heading over the sweep, while `truth` is where the
// head really was. Frame 0 has no drift.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace plumb {

struct SweepOptions {
  double durationS = 12.0;     ///< The whole capture.
  double turnDeg = 360.0;      ///< How far the head turns (to the left) over the capture.
  double frameRateHz = 5.0;    ///< Long Throw rate.
  double pitchDownDeg = 35.0;  ///< Lowest gaze, below the horizon.
  double pitchUpDeg = 5.0;     ///< Highest gaze, above the horizon.
  double nodsPerTurn = 3.0;    ///< Pitch cycles during the turn.
  double walkRadiusM = 0.15;   ///< Sway of the head around the standing point.
  /// Where the capture ends relative to where it starts, in the first head position's level
  /// frame (x right, y up, z backward): zero for a standing capture, a short walk otherwise.
  Eigen::Vector3d walkM = Eigen::Vector3d::Zero();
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
