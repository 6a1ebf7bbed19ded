#pragma once
// The head's path on a walkthrough, and what the headset's tracking reports of it.
//
// The walker looks around a whole turn where the walk starts (the first registration's sweep),
// then walks the route at a steady pace, glancing left and right and nodding between the floor
// and the horizon, and at each stop turns half round. The true path is in the model's mesh
// frame; the device's world frame is where the app started (up to a few metres from the first
// head position, turned any way), WinRT axes (Y up).
//
// Tracking drifts and jumps, as a HoloLens does over tens of metres: the reported poses slide by
// `driftPercent` of the distance walked along a slowly wandering direction, and turn by a random
// walk in heading about the head; now and then tracking is lost for one to three seconds (no
// frames: the device gives them no pose) and found again shifted and turned.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "desktop/sim/WalkRoute.h"

namespace plumb {

struct WalkMotion {
  double speedMps = 1.0;
  double frameRateHz = 5.0;  ///< Long Throw frames a second (1 to 5).
  double eyeHeightM = 1.65;
  double startTurnS = 12.0;  ///< The whole turn where the walk starts.
  double stopTurnS = 6.0;    ///< The half turn at each stop.
  double glanceDeg = 30.0;   ///< Head turned this far either side of the way while walking.
  double glancePeriodS = 5.0;
  double pitchDownDeg = 35.0;
  double pitchUpDeg = 5.0;
  double nodPeriodS = 4.0;
  double appStartM = 3.0;  ///< The app started up to this far from the first head position.
};

struct WalkDrift {
  /// Position drift as a share of the distance walked, in percent; negative: drawn from 0.3 to
  /// 1.3 (what HoloLens users measure with and without world locking).
  double driftPercent = -1.0;
  double headingDegPerSqrtM = 0.03;  ///< Heading random walk.
  double jumpsPer100M = 1.0;         ///< Tracking lost and found again, on average.
};

struct WalkHeadPose {
  double timeS = 0;
  double walkedM = 0;                                      ///< Along the route so far.
  Eigen::Matrix4d truth = Eigen::Matrix4d::Identity();     ///< rig -> world, true.
  Eigen::Matrix4d reported = Eigen::Matrix4d::Identity();  ///< rig -> world, as tracked.
  Vec3f floorMesh = Vec3f::Zero();                         ///< Where the walker stands.
};

struct TrackingJump {
  double lostAtS = 0;  ///< Tracking lost; no frames until foundAtS.
  double foundAtS = 0;
  double walkedM = 0;
  double moveM = 0;    ///< How far the reported world slid when found.
  double turnDeg = 0;  ///< And turned, about the head.
};

struct WalkTrajectory {
  std::vector<WalkHeadPose> poses;  ///< The frames the device records (none while lost).
  std::vector<TrackingJump> jumps;
  double driftPercent = 0;  ///< As drawn or given.
  /// Mesh frame from the device's world frame (the app's start).
  Eigen::Matrix4d T_mesh_from_world = Eigen::Matrix4d::Identity();
};

WalkTrajectory walkTrajectory(const WalkRoute& route, const WalkMotion& motion,
                              const WalkDrift& drift, std::uint64_t seed);

}  // namespace plumb
