#pragma once
// A simulated walkthrough: the Long Throw sensor carried along a route through the building's
// rooms (WalkRoute), with tracking that drifts and jumps (WalkTrajectory), in a site that
// differs from its model along the way, written frame by frame into a recording so that
// memory does not follow the walk's length. The truth gives, for every frame, the pose that
// maps the device's (drifted) world onto the BIM frame at that moment.

#include <cstdint>
#include <string>
#include <vector>

#include "desktop/model/Model.h"
#include "desktop/sim/AsBuiltScene.h"
#include "desktop/sim/LongThrowNoise.h"
#include "desktop/sim/WalkRoute.h"
#include "desktop/sim/WalkTrajectory.h"
#include "headset/capture/RecordingWriter.h"
#include "headset/common/Progress.h"
#include "headset/pack/Pack.h"

namespace plumb {

struct WalkOptions {
  WalkRouteOptions route;
  WalkMotion motion;
  WalkDrift drift;
  /// The site differs from its model in every room the walk enters (drawAsBuilt: a wall built
  /// off, now and then an element missing, clutter and people), kept off the walker's path.
  bool asBuilt = true;
  LongThrowNoise noise;
  std::vector<Vec3f> lut;  ///< Empty: the synthetic Long Throw table.
  std::uint64_t seed = 1;
};

struct WalkFramePose {
  std::uint64_t timestamp = 0;  ///< FILETIME, as the recording's frame.
  /// BIM from the device's world at this frame: where the drifted world lies in the building.
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  int workspace = -1;  ///< Where the walker is.
  double walkedM = 0;
};

struct WalkTruth {
  std::vector<WalkFramePose> framePoses;
  WalkRoute route;
  std::vector<TrackingJump> jumps;
  double driftPercent = 0;
  /// How far from the truth the first frame's pose puts the last frame's head: a single
  /// registration's error at the end of the walk.
  double endDriftM = 0;
  AsBuiltScene::Summary deviations;
  /// truth.json: the first frame's T_bim_from_world at the top, `framePoses` with exact integer
  /// timestamps, the rooms entered (with the pack's names), the jumps and the deviations.
  std::string json(const Pack& pack) const;
};

/// Simulates a walk through `model` among the rooms of `pack` into `writer` (frames added, not
/// finished). Reports "simulating the walk" through `progress` and throws Error(Cancelled) when
/// it is cancelled; throws Error(InvalidArgument) when the building has no walk of the asked
/// rooms (planWalkRoute).
WalkTruth simulateWalk(const Model& model, const Pack& pack, const WalkOptions& options,
                       RecordingWriter& writer, const Progress& progress = {});

}  // namespace plumb
