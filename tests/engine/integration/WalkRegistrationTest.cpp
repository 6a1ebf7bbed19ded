// Registration along a walk (WalkRegistration.h) on simulated walks: in the generated lab it
// must keep the pose within a few centimetres where each room is entered while tracking alone
// drifts away, never accept a wrong pose, and find every tracking break; between twin rooms it
// must name the one the wearer walked into.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "LabSite.h"
#include "SimulatedWalk.h"
#include "desktop/prep/SitePreparation.h"
#include "engine/desktop/BoxModels.h"
#include "headset/capture/RecordingReader.h"
#include "headset/common/Error.h"
#include "headset/registration/WalkRegistration.h"
#include "headset/registration/WalkTracker.h"

namespace plumb {
namespace {

using test::lab;

using test::headError;
using test::simulate;
using test::SimulatedWalk;

double median(const std::vector<double>& v) {
  return test::quantileOf(v, 0.5);
}

TEST(WalkRegistration, HoldsTheLabWalkWhereTrackingAloneDriftsAway) {
  const Model& model = lab().building.model;
  const Pack& pack = lab().prep.pack;
  SimulatedWalk walk;
  simulate(model, pack, test::labWalkOptions(), walk);
  const RecordingReader reader(walk.folder());
  const RegistrationOptions options;
  const RegistrationModel engine(pack, options);
  const WalkRegistration result = registerWalk(reader, engine, options);
  const WalkOdometry& odo = result.odometry;
  ASSERT_EQ(odo.timestamps.size(), walk.truth.framePoses.size());

  // Every break where tracking was lost, found at the first frame after it.
  for (const TrackingJump& jump : walk.truth.jumps) {
    const auto found =
        std::find_if(odo.breaks.begin(), odo.breaks.end(), [&](const TrackingBreak& b) {
          return std::fabs(double(b.timestamp) * 1e-7 -
                           (double(kSimulatedFirstTimestamp) * 1e-7 + jump.foundAtS)) < 0.21;
        });
    EXPECT_NE(found, odo.breaks.end()) << "the jump at " << jump.walkedM << " m";
  }
  EXPECT_EQ(odo.breaks.size(), walk.truth.jumps.size());

  // No registration accepted off the truth by 5 cm or more.
  ASSERT_GE(result.accepted(), 5u);
  for (const WalkAttempt& a : result.attempts) {
    if (!a.accepted) continue;
    EXPECT_LT(headError(a.T_bim_from_world, walk.truth, odo, a.frame), 0.05) << a.why;
  }

  // Where each room is entered: the live pose within a few cm, tracking alone far off.
  const auto first = std::find_if(result.attempts.begin(), result.attempts.end(),
                                  [](const WalkAttempt& a) { return a.accepted; });
  std::vector<double> live, single;
  for (std::size_t f = 1; f < odo.timestamps.size(); ++f) {
    if (walk.truth.framePoses[f].workspace == walk.truth.framePoses[f - 1].workspace) continue;
    if (const std::optional<Eigen::Matrix4d> pose = result.live(f))
      live.push_back(headError(*pose, walk.truth, odo, f));
    if (f >= first->frame) single.push_back(headError(first->T_bim_from_world, walk.truth, odo, f));
  }
  ASSERT_GE(live.size(), 4u);
  EXPECT_LT(median(live), 0.04);
  EXPECT_GT(median(single), 2 * median(live));
}

TEST(WalkRegistration, NamesTheTwinRoomTheWearerWalkedInto) {
  const Model model = test::twinRoomsThroughADoorModel();
  const SitePreparation prep = prepareSite(model, PackParameters{});
  const Pack& pack = prep.pack;
  const RegistrationOptions base;
  const RegistrationModel engine(pack, base);
  ASSERT_EQ(engine.twins().size(), 1u) << "the two rooms are not twins of the pack";
  WalkOptions o = test::shortWalkOptions(int(pack.workspaces.size()), 2);
  o.drift.driftPercent = 1.0;
  SimulatedWalk walk;
  simulate(model, pack, o, walk);
  const RecordingReader reader(walk.folder());
  // The wearer names the room the walk starts in (as in Studio): the kidnapped search alone
  // cannot tell twins apart.
  RegistrationOptions options = base;
  options.prior.near = walk.truth.framePoses.front().workspace;
  const WalkRegistration result = registerWalk(reader, engine, options);
  std::set<int> registeredIn;
  for (const WalkAttempt& a : result.attempts) {
    if (!a.accepted) continue;
    EXPECT_LT(headError(a.T_bim_from_world, walk.truth, result.odometry, a.frame), 0.05)
        << a.why << " in " << a.workspaceName;
    registeredIn.insert(a.workspace);
  }
  const TwinPair& twins = engine.twins().front();
  EXPECT_TRUE(registeredIn.count(twins.a) && registeredIn.count(twins.b))
      << "both twins are entered and registered by continuity";
}

TEST(WalkRegistration, FedFrameByFrameAsTheHeadsetWalksItRegistersAsTheRecordingDoes) {
  // The headset has no recording to read again and does not know its frame rate ahead: the
  // tracker keeps the recent frames itself and learns the rate as the frames come.
  const Model model = test::twinRoomsThroughADoorModel();
  const SitePreparation prep = prepareSite(model, PackParameters{});
  const WalkOptions o = test::shortWalkOptions(int(prep.pack.workspaces.size()), 3);
  SimulatedWalk walk;
  simulate(model, prep.pack, o, walk);
  const RecordingReader reader(walk.folder());
  RegistrationOptions options;
  options.prior.near = walk.truth.framePoses.front().workspace;
  const RegistrationModel engine(prep.pack, options);
  const WalkRegistration recorded = registerWalk(reader, engine, options);

  WalkTracker tracker(engine, options, WalkTrackingOptions{}, FusionOptions{}, reader.lut(),
                      reader.rig2cam());
  std::size_t mostKept = 0;
  for (std::size_t f = 0; f < reader.frameCount(); ++f) {
    const bool registered = tracker.addFrame(reader.frame(f));
    EXPECT_EQ(registered, !tracker.attempts().empty() && tracker.attempts().back().frame == f);
    mostKept = std::max(mostKept, tracker.keptFrames());
    const std::optional<Eigen::Matrix4d> live = tracker.livePose();
    ASSERT_EQ(live.has_value(), recorded.live(f).has_value()) << "frame " << f;
    if (live) {
      EXPECT_EQ(*live, *recorded.live(f)) << "frame " << f;
    }
  }
  // Kept: the longest window's frames (12 s) and one, not the walk.
  const double fps =
      double(reader.frameCount() - 1) /
      (double(reader.timestamp(reader.frameCount() - 1) - reader.timestamp(0)) * 1e-7);
  EXPECT_LE(double(mostKept), WalkTrackingOptions{}.startWindowS * fps + 2);
  EXPECT_LT(mostKept, reader.frameCount());
  // A frame from before the last is refused, and names itself.
  DepthFrame late = reader.frame(0);
  try {
    tracker.addFrame(late);
    ADD_FAILURE() << "a frame from before the last was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not after the frame before it"), std::string::npos)
        << e.what();
  }
  const WalkRegistration live = tracker.finish();
  ASSERT_EQ(live.attempts.size(), recorded.attempts.size());
  ASSERT_GE(live.accepted(), 2u);
  for (std::size_t k = 0; k < live.attempts.size(); ++k) {
    EXPECT_EQ(live.attempts[k].frame, recorded.attempts[k].frame);
    EXPECT_EQ(live.attempts[k].accepted, recorded.attempts[k].accepted);
    EXPECT_EQ(live.attempts[k].T_bim_from_world, recorded.attempts[k].T_bim_from_world);
  }
  EXPECT_EQ(live.segments.size(), recorded.segments.size());
  ASSERT_EQ(live.rooms.size(), recorded.rooms.size());
  for (std::size_t k = 0; k < live.rooms.size(); ++k)
    EXPECT_EQ(live.rooms[k].workspace, recorded.rooms[k].workspace);
}

}  // namespace
}  // namespace plumb
