#pragma once
// A walk simulated into a temporary folder, and how far a pose puts a frame's head from the
// truth: shared by the walk registration and walk review tests.

#include <algorithm>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "desktop/sim/LongThrowLut.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/sim/SimulatedCapture.h"
#include "desktop/sim/WalkSimulator.h"
#include "headset/capture/RecordingWriter.h"
#include "headset/registration/WalkOdometry.h"

namespace plumb::test {

struct SimulatedWalk {
  TempDir dir;
  WalkTruth truth;
  std::string folder() const { return dir.file("walk"); }
};

inline void simulate(const Model& model, const Pack& pack, const WalkOptions& o,
                     SimulatedWalk& out) {
  RecordingWriter writer(out.folder(), syntheticLongThrowLut(), simulatedRigToCamera());
  out.truth = simulateWalk(model, pack, o, writer);
  writer.finish();
}

/// The lab walk of the walk registration and review tests: 40 m through 5 rooms, 1 % drift, 3
/// jumps per 100 m, a site that differs from its model in every room.
inline WalkOptions labWalkOptions() {
  WalkOptions o;
  o.route.minLengthM = 40;
  o.route.minRooms = 5;
  o.route.seed = 3;
  o.drift.driftPercent = 1.0;
  o.drift.jumpsPer100M = 3;
  o.seed = 3;
  return o;
}

/// A short walk through every room of a small pack (`rooms`), on an as-designed site with no
/// tracking jumps: the twin-room and frame-by-frame walk tests'.
inline WalkOptions shortWalkOptions(int rooms, std::uint64_t seed) {
  WalkOptions o;
  o.route.minLengthM = 15;
  o.route.minRooms = rooms;
  o.route.seed = seed;
  o.drift.jumpsPer100M = 0;
  o.asBuilt = false;
  o.seed = seed;
  return o;
}

/// How far `pose` puts the head of frame `f` from where the truth has it.
inline double headError(const Eigen::Matrix4d& pose, const WalkTruth& truth,
                        const WalkOdometry& odo, std::size_t f) {
  return ((pose - truth.framePoses[f].T_bim_from_world) * odo.heads[f].homogeneous())
      .head<3>()
      .norm();
}

/// The `q` quantile of `v` (the value at rank q x size), 0 when empty.
inline double quantileOf(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

}  // namespace plumb::test
