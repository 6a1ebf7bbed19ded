#pragma once
// The HoloLens 2 Long Throw sensor, simulated by ray casting an as-built scene (Embree): a
// 360-degree sweep from a standing position in one workspace of a pack, written as a
// StreamRecorder recording with its ground truth.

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

/// rig -> camera of the simulated device: the depth camera looks forward and 10 degrees down,
/// 8 cm in front of and 2 cm above the head's centre.
Eigen::Matrix4d simulatedRigToCamera();
/// rig -> PV camera (OpenCV axes): looking straight ahead, 9 cm in front of and 3 cm above the
/// head's centre.
Eigen::Matrix4d simulatedRigToPvCamera();

}  // namespace plumb
