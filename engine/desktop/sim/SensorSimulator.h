#pragma once
// The HoloLens 2 Long Throw sensor, simulated by ray casting an as-built scene (Embree): a
// capture (a turn from a standing position, or along a short walk) in one workspace of a pack,
// written as a StreamRecorder recording with its ground truth. As on a device, the recording's
// world origin is where the app started, not where the capture begins.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "desktop/model/Model.h"
#include "desktop/sim/AsBuiltScene.h"
#include "desktop/sim/LongThrowNoise.h"
#include "desktop/sim/PvRenderer.h"
#include "desktop/sim/SweepTrajectory.h"
#include "headset/capture/PvStream.h"
#include "headset/capture/Recording.h"
#include "headset/common/Progress.h"
#include "headset/pack/Pack.h"

namespace plumb {

struct SimulationOptions {
  int workspace = -1;                ///< Pack workspace to stand in (-1: use `standingBim`).
  std::optional<Vec3d> standingBim;  ///< Floor-level standing point (BIM frame, metres).
  std::optional<double> headingDeg;  ///< World -Z (first gaze) heading in BIM, from +X, CCW.
  double eyeHeightM = 1.65;
  SweepOptions sweep;
  /// A walk of up to this length to another standing point of the workspace in view (0: the
  /// capture stands still). Overrides sweep.walkM.
  double roamM = 0;
  /// Where the capture's first head position is in the recording's world frame (a HoloLens
  /// world is a stationary frame made where the app started): a yaw about world +Y and a
  /// translation. Identity: the app started where the capture begins.
  Eigen::Matrix4d worldFromCaptureStart = Eigen::Matrix4d::Identity();
  LongThrowNoise noise;
  DeviationSpec deviations;
  std::vector<Vec3f> lut;  ///< Empty: the synthetic Long Throw table.
  std::uint64_t seed = 1;
  /// Printed markers rendered into a PV stream (every `pvEveryFrames`-th depth frame in which
  /// one is in view, within `pvRangeM`); empty: no PV stream.
  std::vector<PackMarker> pvMarkers;
  int pvEveryFrames = 3;
  double pvRangeM = 2.5;
  PvCamera pvCamera{760, 428, {575, 575, 380, 214}};  ///< The HoloLens 2 PV at 760 x 428.
};

struct SimulationTruth {
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  int workspace = -1;
  std::string workspaceName;
  Vec3d standingBim = Vec3d::Zero();
  double headingDeg = 0;
  double walkM = 0;  ///< How far the capture walked (0: standing).
  AsBuiltScene::Summary deviations;
};

struct Simulation {
  Recording recording;
  std::optional<PvStream> pv;                     ///< With SimulationOptions::pvMarkers.
  std::vector<std::vector<std::uint8_t>> pvGrey;  ///< One grey image per PV frame.
  SimulationTruth truth;
  std::string truthJson() const;
};

/// Throws Error(InvalidArgument) for a workspace out of range or a standing point with no
/// floor below it.
Simulation simulateSweep(const Model& model, const Pack& pack, const SimulationOptions& options,
                         const Progress& progress = {});

/// A world origin where an app might have started: up to `maxDistanceM` away from the capture's
/// start in any direction on the floor, up to 0.5 m higher or lower, turned any way about +Y.
Eigen::Matrix4d randomAppStart(double maxDistanceM, std::uint64_t seed);

/// rig -> camera of the simulated device: the depth camera looks forward and 10 degrees down,
/// 8 cm in front of and 2 cm above the head's centre.
Eigen::Matrix4d simulatedRigToCamera();
/// rig -> PV camera (OpenCV axes): looking straight ahead, 9 cm in front of and 3 cm above the
/// head's centre.
Eigen::Matrix4d simulatedRigToPvCamera();

}  // namespace plumb
