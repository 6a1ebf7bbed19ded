// Registration near an expected pose (RegistrationPrior::pose, PriorSearch.h): the search a walk
// runs at each new room with its last pose and the tracking since. In the generated lab it must
// find the pose the kidnapped search finds from a prior off by up to its radius, refuse a prior
// that is wrong with a reason the wearer can act on, and tell twin rooms apart by where the
// wearer came from.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "LabSite.h"
#include "TestSupport.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/sim/SensorSimulator.h"
#include "engine/desktop/BoxModels.h"
#include "headset/capture/ScanFusion.h"
#include "headset/common/Error.h"
#include "headset/registration/Registration.h"

namespace plumb {
namespace {

using test::lab;
using test::sweepIn;

struct Sweep {
  Simulation sim;
  FusedScan fused;
  PreparedScan scan;  ///< For the kidnapped search (with descriptors).
};

Sweep sweepOf(const Model& model, const Pack& pack, int room, std::uint64_t seed) {
  Sweep s{simulateSweep(model, pack, sweepIn(room, seed)), {}, {}};
  s.fused = fuseRecording(s.sim.recording);
  s.scan = prepareScan(s.fused, pack.parameters);
  return s;
}

/// The options of a search near `expected`.
RegistrationOptions near(const Eigen::Matrix4d& expected) {
  RegistrationOptions o;
  o.prior.pose = PosePrior{};
  o.prior.pose->T_bim_from_world = expected;
  return o;
}

/// The truth of `s` moved `moveM` along `directionRad` and turned `turnDeg` about the headset.
Eigen::Matrix4d truthMoved(const Sweep& s, double moveM, double directionRad, double turnDeg) {
  const Eigen::Matrix4d& truth = s.sim.truth.T_bim_from_world;
  return turnedAndMoved(truth, (truth * s.scan.headsetWorld.homogeneous()).head<3>(),
                        turnDeg * M_PI / 180.0,
                        moveM * Vec3d(std::cos(directionRad), std::sin(directionRad), 0.0));
}

RegistrationResult registerNear(const RegistrationModel& engine, const Sweep& s, const Pack& pack,
                                const Eigen::Matrix4d& expected) {
  const RegistrationOptions o = near(expected);
  return engine.registerScan(prepareScan(s.fused, pack.parameters, o), o);
}

double errorAtHeadset(const Sweep& s, const Eigen::Matrix4d& pose) {
  const Eigen::Vector4d at = s.scan.headsetWorld.homogeneous();
  return (pose * at - s.sim.truth.T_bim_from_world * at).norm();
}

// In every third room of the lab whose sweep the kidnapped search registers, a prior 35 cm and
// 4 degrees off finds the same pose, says how far tracking was off, and needs no descriptors.
TEST(ExpectedPose, FindsThePoseTheKidnappedSearchFindsFromAPriorWithinItsReach) {
  const test::LabSite& site = lab();
  const Pack& pack = site.prep.pack;
  const RegistrationModel engine(pack, RegistrationOptions{});
  int compared = 0;
  for (int room = 0; room < int(pack.workspaces.size()); room += 3) {
    const Sweep s = sweepOf(site.building.model, pack, room, 11 + std::uint64_t(room));
    const RegistrationResult kidnapped = engine.registerScan(s.scan, RegistrationOptions{});
    if (kidnapped.status != RegistrationStatus::Registered) continue;
    ++compared;
    const RegistrationResult r =
        registerNear(engine, s, pack, truthMoved(s, 0.35, 0.7 * room, room % 2 ? 4.0 : -4.0));
    std::printf(
        "room %d: kidnapped %.1f cm in %.0f ms; near the prior %s %.1f cm in %.0f ms, "
        "%.1f cm and %.1f degrees from it\n",
        room, 100 * errorAtHeadset(s, kidnapped.T_bim_from_world), 1000 * kidnapped.totalSeconds,
        registrationStatusName(r.status), 100 * errorAtHeadset(s, r.T_bim_from_world),
        1000 * r.totalSeconds, 100 * r.priorMovedM, r.priorTurnedDeg);
    EXPECT_EQ(r.status, RegistrationStatus::Registered) << r.reason;
    EXPECT_TRUE(r.searchedNearPrior);
    EXPECT_LT(errorAtHeadset(s, r.T_bim_from_world), 0.02);
    EXPECT_NEAR(r.priorMovedM, 0.35, 0.03);
    EXPECT_NEAR(r.priorTurnedDeg, 4.0, 0.3);
    // Walls all round: moved 10 cm or turned 2 degrees any way, the pose loses some of its fit.
    EXPECT_GT(r.firmness, 0.0);
    EXPECT_LT(errorAtHeadset(s, r.T_bim_from_world) - errorAtHeadset(s, kidnapped.T_bim_from_world),
              0.005);
  }
  EXPECT_GE(compared, 4);
}

// A prior that is wrong (tracking jumped, or the wearer walked on unseen) is refused, never
// followed: 1.5 m off, the scan fits only beyond the prior's reach or not at all; 200 m off, no
// room is near it. Each refusal tells the wearer to register without it.
TEST(ExpectedPose, AWrongPriorIsRefusedWithAReason) {
  const test::LabSite& site = lab();
  const Pack& pack = site.prep.pack;
  const RegistrationModel engine(pack, RegistrationOptions{});
  for (const int room : {1, 5, 9}) {
    const Sweep s = sweepOf(site.building.model, pack, room, 30 + std::uint64_t(room));
    for (const double direction : {0.0, 2.1, 4.2}) {
      const RegistrationResult r =
          registerNear(engine, s, pack, truthMoved(s, 1.5, direction, 0.0));
      std::printf("room %d, 1.5 m off along %.1f rad: %s (%s)\n", room, direction,
                  registrationStatusName(r.status), r.reason.c_str());
      EXPECT_NE(r.status, RegistrationStatus::Registered);
      EXPECT_NE(r.reason.find("register without the expected pose"), std::string::npos) << r.reason;
    }
    const RegistrationResult far = registerNear(engine, s, pack, truthMoved(s, 200.0, 1.0, 0.0));
    EXPECT_EQ(far.status, RegistrationStatus::Failed);
    EXPECT_EQ(far.refusal, RegistrationRefusal::NoRoomNearPrior);
    EXPECT_NE(far.reason.find("register without it"), std::string::npos) << far.reason;
  }
}

// Twin rooms (the second the first turned 180 degrees) answer `ambiguous` to the kidnapped
// search; near the pose the wearer walked in with, the right twin is registered, and near the
// other twin's pose, that twin: continuity decides, not the geometry.
TEST(ExpectedPose, ResolvesTwinRoomsByWhereTheWearerCameFrom) {
  const Model model = test::twinRoomsModel();
  const SitePreparation prep = prepareSite(model, PackParameters{});
  const RegistrationModel engine(prep.pack, RegistrationOptions{});
  ASSERT_EQ(engine.twins().size(), 1u);
  const int room = prep.pack.workspaces[0].boundsMax.x() < 6.0f ? 0 : 1;
  const Sweep s = sweepOf(model, prep.pack, room, 3);
  const RegistrationResult kidnapped = engine.registerScan(s.scan, RegistrationOptions{});
  ASSERT_EQ(kidnapped.refusal, RegistrationRefusal::TwinRooms) << kidnapped.reason;
  ASSERT_EQ(kidnapped.twins.size(), 2u);

  const RegistrationResult came = registerNear(engine, s, prep.pack, truthMoved(s, 0.3, 1.0, 3.0));
  EXPECT_EQ(came.status, RegistrationStatus::Registered) << came.reason;
  EXPECT_EQ(came.workspace, room);
  EXPECT_LT(errorAtHeadset(s, came.T_bim_from_world), 0.02);

  const TwinAnswer& other =
      kidnapped.twins[0].workspace == room ? kidnapped.twins[1] : kidnapped.twins[0];
  const RegistrationResult there = registerNear(engine, s, prep.pack, other.T_bim_from_world);
  EXPECT_EQ(there.status, RegistrationStatus::Registered) << there.reason;
  EXPECT_EQ(there.workspace, other.workspace);
  EXPECT_GT(errorAtHeadset(s, there.T_bim_from_world), 1.0);
}

// A scan prepared for the local search has no descriptors: the kidnapped search says so rather
// than searching with none.
TEST(ExpectedPose, TheKidnappedSearchRefusesAScanPreparedWithoutDescriptors) {
  const test::LabSite& site = lab();
  const RegistrationModel engine(site.prep.pack, RegistrationOptions{});
  const Sweep s = sweepOf(site.building.model, site.prep.pack, 2, 5);
  const PreparedScan bare =
      prepareScan(s.fused, site.prep.pack.parameters, near(s.sim.truth.T_bim_from_world));
  EXPECT_TRUE(bare.fine.fpfh.empty());
  EXPECT_THROW((void)engine.registerScan(bare, RegistrationOptions{}), Error);
}

}  // namespace
}  // namespace plumb
