// End to end with known ground truth: a generated lab is prepared into a pack, the simulated
// Long Throw sensor sweeps one of its rooms, and the headset engine fuses the recording and
// registers it against the pack, with the same result at any thread count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <tbb/global_control.h>

#include "ContentError.h"
#include "LabSite.h"
#include "TestSupport.h"
#include "desktop/markers/MarkerPlacement.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/raycast/RayScene.h"
#include "desktop/sim/AsBuiltVariety.h"
#include "desktop/sim/CaptureVariety.h"
#include "desktop/sim/PvRenderer.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/synth/BuildingSynth.h"
#include "engine/desktop/BoxModels.h"
#include "headset/capture/CaptureGuidance.h"
#include "headset/capture/ScanFusion.h"
#include "headset/markers/HybridRegistration.h"
#include "headset/registration/Registration.h"
#include "headset/registration/Scoring.h"

namespace plumb {
namespace {

using Site = test::LabSite;
using test::lab;
using test::sweepIn;

double rotationDeg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d d = a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>().transpose();
  return Eigen::AngleAxisd(d).angle() * 180.0 / M_PI;
}

TEST(SimulateRegister, FusedScanLiesOnTheModelUnderTheTruePose) {
  const Site& site = lab();
  SimulationOptions options;
  options.workspace = 3;
  options.seed = 5;
  const Simulation sim = simulateSweep(site.building.model, site.prep.pack, options);
  const FusedScan fused = fuseRecording(sim.recording);
  ASSERT_GT(fused.points.size(), 10000u);
  const RayScene scene(site.building.model.mesh);
  const Eigen::Matrix4d toModel = sim.truth.T_bim_from_world;
  std::size_t near = 0;
  for (std::size_t i = 0; i < fused.points.size(); i += 7) {
    const Eigen::Vector4d p = toModel * fused.points[i].cast<double>().homogeneous();
    const Vec3f q = (p.head<3>() - site.building.model.origin).cast<float>();
    near += scene.closest(q, 0.03f).found() ? 1 : 0;
  }
  const double share = double(near) / std::ceil(double(fused.points.size()) / 7.0);
  std::printf("%zu fused points, %.3f within 3 cm of the model under the true pose\n",
              fused.points.size(), share);
  EXPECT_GT(share, 0.9);
}

struct Trial {
  RegistrationResult result;
  double translationM = 0;
  double rotationDeg = 0;
  bool correct() const { return translationM < 0.05 && rotationDeg < 1.0; }
};

Trial simulateAndRegister(const Model& model, const Pack& pack, const RegistrationModel& engine,
                          int room, std::uint64_t seed,
                          const RegistrationOptions& registration = {}) {
  SimulationOptions options;
  options.workspace = room;
  options.seed = seed;
  const Simulation sim = simulateSweep(model, pack, options);
  const FusedScan fused = fuseRecording(sim.recording);
  const PreparedScan scan = prepareScan(fused, pack.parameters);
  Trial t;
  t.result = engine.registerScan(scan, registration);
  t.translationM = (t.result.T_bim_from_world.topRightCorner<3, 1>() -
                    sim.truth.T_bim_from_world.topRightCorner<3, 1>())
                       .norm();
  t.rotationDeg = rotationDeg(t.result.T_bim_from_world, sim.truth.T_bim_from_world);
  std::printf(
      "room %d: %s workspace %d fitness %.3f score %.3f margin %.3f (%s) error %.3f m %.3f deg\n",
      room, registrationStatusName(t.result.status), t.result.workspace, t.result.fitness,
      t.result.score, t.result.margin, runnerUpKindName(t.result.runnerUpKind), t.translationM,
      t.rotationDeg);
  return t;
}

TEST(SimulateRegister, NeverConfidentlyWrongAndPreciseWhenRegistered) {
  const Site& site = lab();
  const RegistrationModel engine(site.prep.pack, RegistrationOptions{});
  int registered = 0;
  for (int room : {1, 3, 9, 12}) {
    const Trial t =
        simulateAndRegister(site.building.model, site.prep.pack, engine, room, 40u + room);
    if (t.result.status != RegistrationStatus::Registered) continue;
    ++registered;
    EXPECT_EQ(t.result.workspace, room);
    EXPECT_TRUE(t.correct()) << t.translationM << " m, " << t.rotationDeg << " deg";
  }
  std::printf("%d of 4 lab rooms registered\n", registered);
}

TEST(SimulateRegister, SameResultAtAnyThreadCount) {
  const Site& site = lab();
  const RegistrationModel engine(site.prep.pack, RegistrationOptions{});
  const SimulationOptions options = sweepIn(3, 43);
  const Simulation sim = simulateSweep(site.building.model, site.prep.pack, options);
  const FusedScan fused = fuseRecording(sim.recording);
  const PreparedScan scan = prepareScan(fused, site.prep.pack.parameters);
  std::vector<RegistrationResult> results;
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    std::size_t(threads));
    results.push_back(engine.registerScan(scan, RegistrationOptions{}));
  }
  const RegistrationResult &one = results[0], &two = results[1];
  std::printf("1 and 2 threads: %s, %s in workspace %d and %d, %zu candidates\n",
              registrationStatusName(one.status), registrationStatusName(two.status), one.workspace,
              two.workspace, one.candidates.size());
  EXPECT_EQ(one.workspace, 3);  // the sweep finds its room: the poses compared are real ones
  EXPECT_EQ(one.status, two.status);
  EXPECT_EQ(one.workspace, two.workspace);
  EXPECT_EQ(one.T_bim_from_world, two.T_bim_from_world);
  EXPECT_EQ(one.score, two.score);
  EXPECT_EQ(one.margin, two.margin);
  ASSERT_EQ(one.candidates.size(), two.candidates.size());
  for (std::size_t k = 0; k < one.candidates.size(); ++k) {
    EXPECT_EQ(one.candidates[k].workspace, two.candidates[k].workspace) << k;
    EXPECT_EQ(one.candidates[k].coarseFitness, two.candidates[k].coarseFitness) << k;
    EXPECT_EQ(one.candidates[k].fineScore, two.candidates[k].fineScore) << k;
  }
}

// A HoloLens world origin is where the app started. The same sweep, recorded by an app started
// 30 m away and turned 137 degrees, registers the same: the same room, and the same pose of the
// headset in the building.
TEST(SimulateRegister, TheSameSweepRegistersTheSameWhereverTheAppStarted) {
  const Site& site = lab();
  const RegistrationModel engine(site.prep.pack, RegistrationOptions{});
  Eigen::Matrix4d farAndTurned = Eigen::Matrix4d::Identity();
  farAndTurned.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(137.0 * M_PI / 180.0, Vec3d::UnitY()).toRotationMatrix();
  farAndTurned.topRightCorner<3, 1>() = Vec3d(24.0, -0.4, -18.0);  // 30 m away on the floor
  std::vector<Simulation> sims;
  std::vector<RegistrationResult> results;
  std::vector<PreparedScan> scans;
  for (const Eigen::Matrix4d& start :
       {Eigen::Matrix4d(Eigen::Matrix4d::Identity()), farAndTurned}) {
    SimulationOptions options = sweepIn(1, 41);
    options.worldFromCaptureStart = start;
    sims.push_back(simulateSweep(site.building.model, site.prep.pack, options));
    const FusedScan fused = fuseRecording(sims.back().recording);
    scans.push_back(prepareScan(fused, site.prep.pack.parameters));
    results.push_back(engine.registerScan(scans.back(), RegistrationOptions{}));
  }
  const RegistrationResult &here = results[0], &there = results[1];
  // The headset, where it was, seen in the building by each answer.
  const Vec3d headsetHere = (here.T_bim_from_world * scans[0].headsetWorld.homogeneous()).head<3>();
  const Vec3d headsetThere =
      (there.T_bim_from_world * scans[1].headsetWorld.homogeneous()).head<3>();
  const double apartM = (headsetHere - headsetThere).norm();
  const double turnedDeg =
      rotationDeg(here.T_bim_from_world, there.T_bim_from_world * farAndTurned);
  std::printf(
      "at the origin: %s in %d (score %.3f); 30 m away, turned: %s in %d (score %.3f); "
      "the two poses %.2f mm and %.4f deg apart at the headset\n",
      registrationStatusName(here.status), here.workspace, here.score,
      registrationStatusName(there.status), there.workspace, there.score, apartM * 1000, turnedDeg);
  // The scan frame moves with the world: it is the capture's own.
  EXPECT_LT((scans[1].scanFromWorld * farAndTurned - scans[0].scanFromWorld).norm(), 1e-4);
  ASSERT_EQ(here.status, RegistrationStatus::Registered);
  EXPECT_EQ(there.status, here.status);
  EXPECT_EQ(there.workspace, here.workspace);
  EXPECT_NEAR(there.score, here.score, 0.01);
  EXPECT_LT(apartM, 0.005);
  EXPECT_LT(turnedDeg, 0.05);
  // Both right, against each recording's own truth.
  for (std::size_t k = 0; k < 2; ++k) {
    const Eigen::Vector4d at = scans[k].headsetWorld.homogeneous();
    EXPECT_LT((results[k].T_bim_from_world * at - sims[k].truth.T_bim_from_world * at).norm(), 0.05)
        << k;
    EXPECT_LT(rotationDeg(results[k].T_bim_from_world, sims[k].truth.T_bim_from_world), 1.0) << k;
  }
}

// Half a turn leaves half the room unseen. The capture says which way to turn, from where the
// wearer looks at its end; a refusal carries it.
TEST(SimulateRegister, APartialSweepSaysWhichWayToTurn) {
  const Site& site = lab();
  const RegistrationModel engine(site.prep.pack, RegistrationOptions{});
  SimulationOptions options = sweepIn(1, 41);
  options.sweep.turnDeg = 180;
  options.sweep.durationS = 6;
  const Simulation sim = simulateSweep(site.building.model, site.prep.pack, options);
  const FusedScan fused = fuseRecording(sim.recording);
  const std::optional<MissingView> view = widestMissingView(fused, FusionOptions{}.sectorMinPoints);
  ASSERT_TRUE(view);
  const PreparedScan scan = prepareScan(fused, site.prep.pack.parameters);
  const RegistrationResult r = engine.registerScan(scan, RegistrationOptions{});
  std::printf("half a turn: %.0f degrees missing, %.0f degrees from the last gaze; %s: %s\n",
              view->widthDeg, view->turnDeg, registrationStatusName(r.status), r.reason.c_str());
  // The head turned left through 180 degrees (and the gaze nods, so the edges blur): what is
  // missing is about half the room, and it is behind the wearer.
  EXPECT_GE(view->widthDeg, 120);
  EXPECT_LE(view->widthDeg, 210);
  EXPECT_GT(std::fabs(view->turnDeg), 45);
  EXPECT_NE(scan.captureGuidance.find("degrees of the room are not scanned yet"),
            std::string::npos);
  if (r.status != RegistrationStatus::Registered) {
    EXPECT_NE(r.guidance.find(scan.captureGuidance), std::string::npos);
    EXPECT_NE(r.reason.find(scan.captureGuidance), std::string::npos);
  } else {
    EXPECT_EQ(r.guidance, "");
  }
}

// Live capture guidance: fused frame by frame as on the device, the capture says while it
// sweeps what is still missing. The missing part shrinks as the head turns, and when the
// capture stops the words are the ones a refusal would carry; a whole turn ends with nothing
// left to say.
TEST(SimulateRegister, LiveGuidanceFollowsTheSweep) {
  const Site& site = lab();
  for (const double turnDeg : {180.0, 360.0}) {
    SimulationOptions options = sweepIn(1, 41);
    options.sweep.turnDeg = turnDeg;
    const Simulation sim = simulateSweep(site.building.model, site.prep.pack, options);
    ScanFusion fusion;
    double firstMissingDeg = 0, lastMissingDeg = 0;
    std::string firstWords;
    for (const DepthFrame& frame : sim.recording.frames) {
      fusion.addFrame(frame, sim.recording.lut, sim.recording.rig2cam);
      const std::optional<MissingView> view =
          widestMissingView(fusion.coverage(), FusionOptions{}.sectorMinPoints);
      lastMissingDeg = view ? view->widthDeg : 0;
      if (firstWords.empty()) {
        firstWords = liveGuidance(fusion);
        firstMissingDeg = lastMissingDeg;
      }
    }
    const std::string lastWords = liveGuidance(fusion);
    std::printf("a %.0f-degree turn: first \"%s\", last \"%s\"\n", turnDeg, firstWords.c_str(),
                lastWords.c_str());
    EXPECT_NE(firstWords.find("not scanned yet"), std::string::npos);
    EXPECT_LT(lastMissingDeg, firstMissingDeg);
    EXPECT_EQ(lastWords, captureGuidance(fuseRecording(sim.recording)));
    if (turnDeg == 360.0) {
      EXPECT_EQ(lastWords, "");
    } else {
      EXPECT_NE(lastWords, "");
    }
  }
}

// The benchmark's captures: each kind within the ranges it documents, a roam walks, and the app
// always started somewhere else.
TEST(SimulateRegister, CaptureKindsDrawWhatTheySay) {
  const Site& site = lab();
  for (CaptureKind kind :
       {CaptureKind::Standard, CaptureKind::Sweep, CaptureKind::Partial, CaptureKind::Roam}) {
    for (std::uint64_t seed : {3u, 4u}) {
      SimulationOptions options = sweepIn(1, seed);
      drawCapture(kind, seed, options);
      const Vec3d appOffset = options.worldFromCaptureStart.topRightCorner<3, 1>();
      EXPECT_GT(appOffset.norm(), 0.0);
      EXPECT_LE(Eigen::Vector2d(appOffset.x(), appOffset.z()).norm(), kAppStartMaxDistanceM);
      if (kind == CaptureKind::Standard) {
        EXPECT_EQ(options.eyeHeightM, SimulationOptions{}.eyeHeightM);
        EXPECT_EQ(options.sweep.turnDeg, 360);
        continue;
      }
      EXPECT_GE(options.eyeHeightM, 1.2);
      EXPECT_LE(options.eyeHeightM, 1.9);
      EXPECT_GE(options.sweep.frameRateHz, 1);
      EXPECT_LE(options.sweep.frameRateHz, 5);
      EXPECT_GE(options.sweep.pitchDownDeg, 25);
      if (kind == CaptureKind::Partial) {
        EXPECT_LT(options.sweep.turnDeg, 360);
      }
      if (kind != CaptureKind::Roam) continue;
      const Simulation sim = simulateSweep(site.building.model, site.prep.pack, options);
      std::printf("roam, seed %d: walked %.2f m, %zu frames\n", int(seed), sim.truth.walkM,
                  sim.recording.frames.size());
      EXPECT_GT(sim.truth.walkM, 0.5 * options.roamM);
      EXPECT_LE(sim.truth.walkM, options.roamM + 1e-6);
    }
  }
}

// A site that differs from its model: a wall off, perhaps an element missing, clutter. The
// changes are found from the geometry and applied; registration is never confidently wrong.
TEST(SimulateRegister, AsBuiltSitesAreDrawnFromTheRoomsGeometry) {
  const Site& site = lab();
  const RegistrationModel engine(site.prep.pack, RegistrationOptions{});
  const RoomElements elements = roomElements(site.building.model, site.prep.pack, 1);
  ASSERT_GE(elements.walls.size(), 2u);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SimulationOptions options = sweepIn(1, 40 + seed);
    options.deviations = drawAsBuilt(site.building.model, site.prep.pack, 1, seed);
    ASSERT_EQ(options.deviations.move.size(), 1u);
    const float offset = options.deviations.move[0].offsetM.norm();
    EXPECT_GE(offset, 0.015f);
    EXPECT_LE(offset, 0.1f);
    const Simulation sim = simulateSweep(site.building.model, site.prep.pack, options);
    EXPECT_EQ(sim.truth.deviations.moved.size(), 1u);
    EXPECT_GE(sim.truth.deviations.clutter.size(), 1u);
    const FusedScan fused = fuseRecording(sim.recording);
    const PreparedScan scan = prepareScan(fused, site.prep.pack.parameters);
    const RegistrationResult r = engine.registerScan(scan, RegistrationOptions{});
    const Eigen::Vector4d at = scan.headsetWorld.homogeneous();
    const double errorM = (r.T_bim_from_world * at - sim.truth.T_bim_from_world * at).norm();
    std::printf("as-built seed %d: wall %.1f cm off, %zu missing, %zu clutter: %s, %.1f cm\n",
                int(seed), offset * 100, sim.truth.deviations.removed.size(),
                sim.truth.deviations.clutter.size(), registrationStatusName(r.status),
                errorM * 100);
    if (r.status == RegistrationStatus::Registered) {
      EXPECT_LT(errorM, 0.05);
    }
  }
}

/// The workspace whose probes lie mostly at x below `x`.
int workspaceWestOf(const Pack& pack, float x) {
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    const PackWorkspace& ws = pack.workspaces[w];
    if (ws.boundsMax.x() < x) return int(w);
  }
  return -1;
}

// Twins are found from the model alone: the second room is the first turned 180 degrees. A
// sweep in either answers `ambiguous` and names both with their poses, the right one among
// them; told which room (a prior), it registers. Two rooms of different size have no twin, nor
// has a room that two workspaces share.
TEST(SimulateRegister, TwinRoomsAreNamedAndAPriorResolvesThem) {
  const Model model = test::twinRoomsModel();
  const SitePreparation prep = prepareSite(model, PackParameters{});
  ASSERT_EQ(prep.pack.workspaces.size(), 2u);
  const RegistrationModel engine(prep.pack, RegistrationOptions{});
  ASSERT_EQ(engine.twins().size(), 1u);
  const TwinPair& pair = engine.twins().front();
  std::printf("twins %d and %d: shells %.3f on each other, found in %.0f ms\n", pair.a, pair.b,
              pair.fitness, engine.twinSeconds() * 1000);
  EXPECT_GT(pair.fitness, 0.9);
  // The motion takes room A's column onto room B's (A's column centre (0.85, 0.75) turned about
  // the room centre (2.5, 1.75) and moved 12 m: (16.15, 2.75)).
  const int west = workspaceWestOf(prep.pack, 6.0f);
  ASSERT_GE(west, 0);
  const Eigen::Matrix4f eastFromWest = west == pair.a ? pair.bFromA : pair.bFromA.inverse();
  const Vec3f column = (Vec3d(0.85, 0.75, 1.0) - prep.pack.origin).cast<float>();
  const Vec3f twinColumn = (Vec3d(16.15, 2.75, 1.0) - prep.pack.origin).cast<float>();
  EXPECT_LT((transformPoint(eastFromWest, column) - twinColumn).norm(), 0.03f);

  for (std::uint64_t seed : {1u, 2u}) {
    SimulationOptions options = sweepIn(west, seed);
    const Simulation sim = simulateSweep(model, prep.pack, options);
    const FusedScan fused = fuseRecording(sim.recording);
    const PreparedScan scan = prepareScan(fused, prep.pack.parameters);
    const RegistrationResult r = engine.registerScan(scan, RegistrationOptions{});
    std::printf("twin sweep, seed %d: %s: %s\n", int(seed), registrationStatusName(r.status),
                r.reason.c_str());
    const Eigen::Vector4d at = scan.headsetWorld.homogeneous();
    const auto right = [&](const Eigen::Matrix4d& pose) {
      return (pose * at - sim.truth.T_bim_from_world * at).norm() < 0.05 &&
             rotationDeg(pose, sim.truth.T_bim_from_world) < 1.0;
    };
    EXPECT_EQ(r.status, RegistrationStatus::Ambiguous);
    EXPECT_EQ(r.refusal, RegistrationRefusal::TwinRooms);
    ASSERT_EQ(r.twins.size(), 2u);
    EXPECT_NE(r.twins[0].workspace, r.twins[1].workspace);
    EXPECT_TRUE(right(r.twins[0].T_bim_from_world) || right(r.twins[1].T_bim_from_world));
    EXPECT_NE(r.reason.find(prep.pack.workspaces[0].name), std::string::npos);
    EXPECT_NE(r.reason.find(prep.pack.workspaces[1].name), std::string::npos);

    RegistrationOptions told;
    told.prior.workspaces = {west};
    const RegistrationResult resolved = engine.registerScan(scan, told);
    EXPECT_EQ(resolved.status, RegistrationStatus::Registered) << resolved.reason;
    EXPECT_EQ(resolved.workspace, west);
    EXPECT_TRUE(right(resolved.T_bim_from_world));
    // Near the west room (the last one registered, say): every room searched, the twin chosen.
    RegistrationOptions nearWest;
    nearWest.prior.near = west;
    const RegistrationResult chosen = engine.registerScan(scan, nearWest);
    EXPECT_EQ(chosen.status, RegistrationStatus::Registered) << chosen.reason;
    EXPECT_EQ(chosen.workspace, west);
    EXPECT_TRUE(right(chosen.T_bim_from_world));
    EXPECT_EQ(chosen.twins.size(), 2u);
    // Near the east room instead: the east twin's pose, which is not where the sweep was.
    RegistrationOptions nearEast;
    nearEast.prior.near = 1 - west;
    const RegistrationResult other = engine.registerScan(scan, nearEast);
    EXPECT_EQ(other.workspace, 1 - west);
    EXPECT_FALSE(right(other.T_bim_from_world));
  }

  // The same room in two workspaces (as a preparation may split a room) is one room, not twins.
  Pack doubled = prep.pack;
  doubled.workspaces = {prep.pack.workspaces[std::size_t(west)],
                        prep.pack.workspaces[std::size_t(west)]};
  EXPECT_TRUE(RegistrationModel(doubled, RegistrationOptions{}).twins().empty());

  const Model unlike = test::twinRoomsModel(true);
  const SitePreparation unlikePrep = prepareSite(unlike, PackParameters{});
  const RegistrationModel unlikeEngine(unlikePrep.pack, RegistrationOptions{});
  EXPECT_TRUE(unlikeEngine.twins().empty());
}

TEST(SimulateRegister, SymmetricRoomIsAmbiguous) {
  const Model model = test::symmetricRoomModel();
  const SitePreparation prep = prepareSite(model, PackParameters{});
  ASSERT_EQ(prep.pack.workspaces.size(), 1u);
  const RegistrationModel engine(prep.pack, RegistrationOptions{});
  for (std::uint64_t seed : {1u, 2u}) {
    const Trial t = simulateAndRegister(model, prep.pack, engine, 0, seed);
    EXPECT_NE(t.result.status, RegistrationStatus::Registered);
    EXPECT_EQ(t.result.runnerUpKind, RunnerUpKind::SameRoom);
  }
}

// A standing sweep in a corridor sees a few metres of it, and the same few metres stand
// elsewhere along it: without looking at the corridor's other places, three of six sweeps in the
// lab's corridor registered 4.6 to 24 m from where they were, with margins up to 0.24. The other
// places rival the leader; where one fits as well the answer is `ambiguous` and says where else
// the view is seen. (One of the six is still wrong: issue 16's closing note.)
TEST(SimulateRegister, TheCorridorsOtherPlacesTurnConfidentMistakesIntoAmbiguity) {
  const Site& site = lab();
  int corridor = 0;
  const auto length = [&](int w) {
    const PackWorkspace& room = site.prep.pack.workspaces[std::size_t(w)];
    return (room.boundsMax - room.boundsMin).head<2>().maxCoeff();
  };
  for (int w = 1; w < int(site.prep.pack.workspaces.size()); ++w)
    if (length(w) > length(corridor)) corridor = w;
  RegistrationOptions noSlides;
  noSlides.maxSlides = 0;
  struct Count {
    int right = 0, wrong = 0, elsewhere = 0;
  };
  std::vector<Count> counts;
  for (const RegistrationOptions& options : {RegistrationOptions{}, noSlides}) {
    const RegistrationModel engine(site.prep.pack, options);
    Count c;
    for (std::uint64_t seed : {3u, 7u, 11u, 19u, 29u, 31u}) {
      const Trial t =
          simulateAndRegister(site.building.model, site.prep.pack, engine, corridor, seed, options);
      if (t.result.status == RegistrationStatus::Registered) (t.correct() ? c.right : c.wrong) += 1;
      if (t.result.status != RegistrationStatus::Ambiguous ||
          t.result.runnerUpKind != RunnerUpKind::SameRoom)
        continue;
      std::printf("  %s\n", t.result.reason.c_str());
      c.elsewhere += t.result.reason.find("the same view is seen") != std::string::npos ? 1 : 0;
    }
    std::printf("corridor %d (%.0f m), %s: %d right, %d wrong, %d ambiguous naming a place\n",
                corridor, length(corridor), options.maxSlides ? "its other places" : "without them",
                c.right, c.wrong, c.elsewhere);
    counts.push_back(c);
  }
  // Fewer confident mistakes, and every answer the places changed (a mistake, or a right one
  // within the margin of a place as alike far away) became ambiguous, naming the place.
  EXPECT_LT(counts[0].wrong, counts[1].wrong);
  EXPECT_GE(counts[0].elsewhere,
            (counts[1].wrong - counts[0].wrong) + std::max(0, counts[1].right - counts[0].right));
}

TEST(SimulateRegister, AMarkerResolvesTheSymmetricRoomAndTheGeometryCorrectsItsPitch) {
  const Model model = test::symmetricRoomModel();
  SitePreparation prep = prepareSite(model, PackParameters{});
  ASSERT_EQ(prep.pack.workspaces.size(), 1u);
  AutoMarkerOptions one;
  one.count = 1;
  prep.pack.markers = placeMarkersAutomatically(prep.pack, one);
  const RegistrationModel engine(prep.pack, RegistrationOptions{});
  const RayScene scene(model.mesh);
  SimulationOptions options;
  options.workspace = 0;
  options.seed = 1;
  const Simulation sim = simulateSweep(model, prep.pack, options);
  const FusedScan fused = fuseRecording(sim.recording);
  const PreparedScan scan = prepareScan(fused, prep.pack.parameters);
  const RegistrationResult geometry = engine.registerScan(scan, RegistrationOptions{});
  ASSERT_NE(geometry.status, RegistrationStatus::Registered);  // it looks the same turned

  // The code seen face on from 1.5 m: its pitch is the least certain.
  const MarkerSighting sighting =
      sightMarker(&scene, model.origin, prep.pack.markers, prep.pack.markers[0],
                  sim.truth.T_bim_from_world, 1.5, 0.0);
  ASSERT_EQ(sighting.detections.size(), 1u);
  const MarkerPose qr = poseFromMarkers(prep.pack.markers, sighting.detections);
  ASSERT_TRUE(qr.found) << qr.reason;
  const HybridPose hybrid = combineWithMarkers(prep.pack, scan, geometry, qr);
  EXPECT_EQ(hybrid.method, PoseMethod::Hybrid) << hybrid.reason;
  // Content 10 m ahead of where the headset started.
  const Vec3d start = sim.truth.T_bim_from_world.topRightCorner<3, 1>();
  const auto [qrLateral, qrVertical] = test::contentError(
      qr.T_bim_from_world, sim.truth.T_bim_from_world, start, Vec3d::UnitX(), 10);
  const auto [lateral, vertical] = test::contentError(
      hybrid.T_bim_from_world, sim.truth.T_bim_from_world, start, Vec3d::UnitX(), 10);
  std::printf(
      "symmetric room, 10 m ahead: QR only %.1f cm lateral, %.1f cm vertical; hybrid %.1f "
      "cm, %.1f cm (%s)\n",
      qrLateral * 100, qrVertical * 100, lateral * 100, vertical * 100, hybrid.reason.c_str());
  EXPECT_LT(rotationDeg(hybrid.T_bim_from_world, sim.truth.T_bim_from_world), 0.3);
  EXPECT_LT(lateral, 0.05);
  EXPECT_LT(vertical, 0.05);
  EXPECT_LT(vertical + lateral, qrVertical + qrLateral);
}

}  // namespace
}  // namespace plumb
