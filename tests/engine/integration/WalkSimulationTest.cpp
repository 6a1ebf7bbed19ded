// The simulated walkthrough (WalkSimulator.h) in the generated lab: a route a person can walk
// through the doors into room after room, tracking that drifts with the distance walked and
// jumps after a loss, and a truth whose every frame pose puts that frame's depth on the site.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "LabSite.h"
#include "TestSupport.h"
#include "desktop/raycast/RayScene.h"
#include "desktop/sim/LongThrowLut.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/sim/WalkGraph.h"
#include "desktop/sim/WalkSimulator.h"
#include "headset/capture/RecordingReader.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using test::lab;

WalkRouteOptions routeOf(double metres, int rooms, std::uint64_t seed) {
  WalkRouteOptions o;
  o.minLengthM = metres;
  o.minRooms = rooms;
  o.seed = seed;
  return o;
}

/// The head position, in BIM, that `T_bim_from_world` gives the rig pose `rig2world`.
Vec3d headIn(const Eigen::Matrix4d& T_bim_from_world, const Eigen::Matrix4d& rig2world) {
  return (T_bim_from_world * rig2world).topRightCorner<3, 1>();
}

TEST(WalkRoute, GoesThroughTheDoorsIntoRoomAfterRoomAlongWalkableSteps) {
  const Model& model = lab().building.model;
  const Pack& pack = lab().prep.pack;
  const WalkRoute route = planWalkRoute(model, pack, routeOf(40, 6, 5));
  EXPECT_GE(route.lengthM, 40.0);
  EXPECT_GE(route.rooms.size(), 6u);
  EXPECT_EQ(std::set<int>(route.rooms.begin(), route.rooms.end()).size(), route.rooms.size());
  const Model open = withDoorsOpen(model);
  const RayScene scene(open.mesh);
  const WalkGraph graph(pack, open, scene);
  double length = 0;
  for (std::size_t k = 1; k < route.corners.size(); ++k) {
    EXPECT_TRUE(graph.walkable(route.corners[k - 1], route.corners[k])) << "step " << k;
    length += (route.corners[k] - route.corners[k - 1]).norm();
  }
  EXPECT_NEAR(length, route.lengthM, 1e-3);
  EXPECT_TRUE(std::is_sorted(route.stops.begin(), route.stops.end()));
  EXPECT_EQ(route.stops.back(), route.corners.size() - 1);
  // The rooms are those of the trail, in the order it enters them.
  std::vector<int> entered;
  for (const int w : route.trailWorkspaces)
    if (std::find(entered.begin(), entered.end(), w) == entered.end()) entered.push_back(w);
  EXPECT_EQ(entered, route.rooms);
  // A straight step from one room into another passes a door of the closed building or an
  // opening: the doors it passes are the model's doors.
  for (const std::string& id : route.openDoors) {
    const auto it = std::find_if(model.elements.begin(), model.elements.end(),
                                 [&](const ModelElement& e) { return e.globalId == id; });
    ASSERT_NE(it, model.elements.end());
    EXPECT_TRUE(isDoor(*it)) << id;
  }
}

TEST(WalkRoute, ABuildingWithTooFewRoomsIsRefusedSayingHowMany) {
  const std::size_t rooms = lab().prep.pack.workspaces.size();
  try {
    planWalkRoute(lab().building.model, lab().prep.pack, routeOf(20, int(rooms) + 1, 1));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(e.detail().find(std::to_string(rooms + 1) + " rooms"), std::string::npos)
        << e.detail();
  }
}

TEST(WalkTrajectory, DriftFollowsTheDistanceWalkedAndFrameZeroHasNone) {
  const WalkRoute route = planWalkRoute(lab().building.model, lab().prep.pack, routeOf(60, 6, 2));
  for (const double percent : {0.3, 1.3}) {
    std::vector<double> shares;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      WalkDrift drift;
      drift.driftPercent = percent;
      drift.jumpsPer100M = 0;
      const WalkTrajectory walk = walkTrajectory(route, WalkMotion{}, drift, seed);
      EXPECT_TRUE(walk.jumps.empty());
      EXPECT_TRUE(walk.poses.front().reported.isApprox(walk.poses.front().truth, 1e-12));
      const WalkHeadPose& last = walk.poses.back();
      // The reported world laid on the true one at the start: how far it puts the last head.
      const double error =
          (last.reported.topRightCorner<3, 1>() - last.truth.topRightCorner<3, 1>()).norm();
      shares.push_back(100 * error / last.walkedM);
    }
    std::sort(shares.begin(), shares.end());
    const double median = 0.5 * (shares[3] + shares[4]);
    // 0.2-0.55 % of the walk for 0.3 % and 1.1-1.5 % for 1.3 % (the heading's random walk
    // adds to the slide) on this route.
    EXPECT_GT(median, 0.6 * percent) << percent;
    EXPECT_LT(median, 1.5 * percent + 0.2) << percent;
  }
}

TEST(WalkTrajectory, TrackingLostLeavesAGapAndComesBackMoved) {
  const WalkRoute route = planWalkRoute(lab().building.model, lab().prep.pack, routeOf(60, 6, 3));
  WalkDrift drift;
  drift.driftPercent = 0.3;
  drift.jumpsPer100M = 6;
  const WalkTrajectory walk = walkTrajectory(route, WalkMotion{}, drift, 11);
  ASSERT_FALSE(walk.jumps.empty());
  for (const TrackingJump& jump : walk.jumps) {
    EXPECT_GE(jump.foundAtS - jump.lostAtS, 1.0);
    EXPECT_LE(jump.foundAtS - jump.lostAtS, 3.0 + 1e-9);
    const auto after = std::find_if(walk.poses.begin(), walk.poses.end(),
                                    [&](const WalkHeadPose& p) { return p.timeS >= jump.lostAtS; });
    ASSERT_NE(after, walk.poses.begin());
    ASSERT_NE(after, walk.poses.end());
    EXPECT_GE(after->timeS, jump.foundAtS - 1e-9) << "a frame while tracking was lost";
    // The world found again is off the one lost by the jump (and a few cm of drift).
    const WalkHeadPose& before = *(after - 1);
    const Eigen::Matrix4d lost = before.truth * before.reported.inverse();
    const Eigen::Matrix4d found = after->truth * after->reported.inverse();
    const double moved = (headIn(lost, after->reported) - headIn(found, after->reported)).norm();
    EXPECT_GT(moved, 0.5 * jump.moveM);
    EXPECT_GE(jump.moveM, 0.2);
    EXPECT_GE(std::fabs(jump.turnDeg), 1.0);
  }
  const WalkTrajectory again = walkTrajectory(route, WalkMotion{}, drift, 11);
  ASSERT_EQ(again.poses.size(), walk.poses.size());
  EXPECT_TRUE(again.poses.back().reported.isApprox(walk.poses.back().reported, 0));
}

/// The `share` quantile of the distances from the model of frame `frame`'s depth, every 7th
/// pixel, laid into the BIM frame with `T_bim_from_world` (up to 1 m; -1 for a frame with
/// little depth).
double offModel(const RecordingReader& reader, std::size_t frame,
                const Eigen::Matrix4d& T_bim_from_world, const RayScene& model, const Vec3d& origin,
                double share = 0.5) {
  const DepthFrame depth = reader.frame(frame);
  const Eigen::Matrix4d meshFromCamera =
      T_bim_from_world * depth.rig2world * reader.rig2cam().inverse();
  std::vector<float> off;
  for (std::size_t i = 0; i < depth.depthMm.size(); i += 7) {
    if (depth.depthMm[i] == 0) continue;
    const Vec3d cam = reader.lut()[i].cast<double>() * (depth.depthMm[i] / 1000.0);
    const Vec3d bim = (meshFromCamera * cam.homogeneous()).head<3>();
    off.push_back(model.closest((bim - origin).cast<float>(), 1.0f).distance);
  }
  if (off.size() < 100) return -1;
  const auto at = off.begin() + std::ptrdiff_t(share * double(off.size() - 1));
  std::nth_element(off.begin(), at, off.end());
  return *at;
}

TEST(WalkSimulator, EveryFramePosePutsItsDepthOnTheSite) {
  const Model& model = lab().building.model;
  const Pack& pack = lab().prep.pack;
  test::TempDir dir;
  WalkOptions o;
  o.route = routeOf(40, 5, 7);
  o.motion.frameRateHz = 2;
  o.drift.driftPercent = 1.0;
  o.drift.jumpsPer100M = 3;
  o.asBuilt = false;
  o.seed = 7;
  WalkTruth truth;
  {
    RecordingWriter writer(dir.file("walk"), syntheticLongThrowLut(), simulatedRigToCamera());
    truth = simulateWalk(model, pack, o, writer);
    writer.finish();
  }
  const RecordingReader reader(dir.file("walk"));
  ASSERT_EQ(reader.frameCount(), truth.framePoses.size());
  for (std::size_t f = 0; f < reader.frameCount(); ++f)
    ASSERT_EQ(reader.timestamp(f), truth.framePoses[f].timestamp);
  const RayScene scene(model.mesh);
  std::size_t checked = 0;
  for (std::size_t f = 0; f < reader.frameCount(); f += 9) {
    const double off =
        offModel(reader, f, truth.framePoses[f].T_bim_from_world, scene, model.origin);
    if (off < 0) continue;  // a frame facing a wall close up
    EXPECT_LT(off, 0.01) << "frame " << f;
    ++checked;
  }
  EXPECT_GT(checked, reader.frameCount() / 12);
  // The first frame's pose no longer holds at the end: the walk drifted.
  const std::size_t last = reader.frameCount() - 1;
  EXPECT_GT(truth.endDriftM, 0.1);
  const double fromStart =
      offModel(reader, last, truth.framePoses.front().T_bim_from_world, scene, model.origin, 0.8);
  const double right =
      offModel(reader, last, truth.framePoses[last].T_bim_from_world, scene, model.origin, 0.8);
  EXPECT_GT(fromStart, 0.05);
  EXPECT_LT(right, 0.02);
  const Vec3d end = headIn(truth.framePoses[last].T_bim_from_world, reader.rig2world(last));
  EXPECT_NEAR(
      (headIn(truth.framePoses.front().T_bim_from_world, reader.rig2world(last)) - end).norm(),
      truth.endDriftM, 1e-9);
  // Every frame knows its room, and the rooms entered are the route's.
  std::set<int> rooms;
  for (const WalkFramePose& p : truth.framePoses) rooms.insert(p.workspace);
  EXPECT_EQ(rooms, std::set<int>(truth.route.rooms.begin(), truth.route.rooms.end()));
}

}  // namespace
}  // namespace plumb
