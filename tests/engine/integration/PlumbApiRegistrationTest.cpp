// The C API (plumb/plumb.h) against the engine it wraps, on the generated lab: a sweep fed
// frame by frame through plumbCaptureAddDepthFrame registers exactly as the C++ engine
// registers the recording (the same pose to the bit, the same stages and work), from a pack
// opened from its file or from memory; with a pose prior it searches near it; a capture of
// points with viewpoints registers; a progress function cancels; a walk fed through
// plumbWalkAddDepthFrame answers as registerWalk does; and the session log gets the records
// the CLI writes.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "LabSite.h"
#include "SimulatedWalk.h"
#include "TestSupport.h"
#include "desktop/pack/PackWriter.h"
#include "engine/desktop/BoxModels.h"
#include "headset/capture/RecordingReader.h"
#include "headset/registration/Registration.h"
#include "headset/registration/WalkRegistration.h"
#include "headset/session/RegistrationRecords.h"
#include "headset/session/SessionLog.h"
#include "plumb/plumb.h"

namespace plumb {
namespace {

using test::lab;
using test::TempDir;

Eigen::Matrix4d fromRowMajor(const double m[16]) {
  Eigen::Matrix4d out;
  for (int k = 0; k < 16; ++k) out(k / 4, k % 4) = m[k];
  return out;
}

void toRowMajor(const Eigen::Matrix4d& m, double out[16]) {
  for (int k = 0; k < 16; ++k) out[k] = m(k / 4, k % 4);
}

/// The camera of `lut` and `rig2cam` as the C API takes it.
struct Camera {
  std::vector<float> rays;
  PlumbDepthCamera camera{};
  Camera(const std::vector<Eigen::Vector3f>& lut, const Eigen::Matrix4d& rig2cam) {
    for (const Eigen::Vector3f& r : lut) rays.insert(rays.end(), {r.x(), r.y(), r.z()});
    camera.rays = rays.data();
    toRowMajor(rig2cam, camera.rig_to_camera);
  }
};

PlumbDepthFrame cFrame(const DepthFrame& frame) {
  PlumbDepthFrame out{};
  out.timestamp = frame.timestamp;
  out.depth_mm = frame.depthMm.data();
  toRowMajor(frame.rig2world, out.rig_to_world);
  return out;
}

/// The lab's pack on disk, and one standing sweep in room 3.
struct LabSweep {
  TempDir dir;
  std::string packPath = dir.file("lab.plumbpack");
  Simulation sim = simulateSweep(lab().building.model, lab().prep.pack, test::sweepIn(3, 5));
  LabSweep() { writePackFile(lab().prep.pack, packPath); }
};

const LabSweep& labSweep() {
  static const LabSweep sweep;
  return sweep;
}

PlumbCapture capturedSweep(const Recording& recording) {
  const Camera camera(recording.lut, recording.rig2cam);
  PlumbCapture capture = nullptr;
  EXPECT_EQ(plumbCaptureNew(&camera.camera, &capture), PLUMB_OK) << plumbLastErrorMessage();
  for (const DepthFrame& frame : recording.frames) {
    const PlumbDepthFrame f = cFrame(frame);
    EXPECT_EQ(plumbCaptureAddDepthFrame(capture, &f), PLUMB_OK) << plumbLastErrorMessage();
  }
  return capture;
}

PlumbResultInfo infoOf(PlumbResult result) {
  PlumbResultInfo info{};
  EXPECT_EQ(plumbResultGetInfo(result, &info), PLUMB_OK);
  return info;
}

TEST(PlumbApi, RegistersASweepExactlyAsTheEngineDoes) {
  const LabSweep& s = labSweep();
  // The C++ engine, as the CLI runs it (RegisterJob).
  const RegistrationOptions options;
  const PackFile file(s.packPath, registrationPackLoad(options));
  const RegistrationModel model(file.pack(), options, &file);
  const PreparedScan scan =
      prepareScan(fuseRecording(s.sim.recording), file.pack().parameters, options);
  const RegistrationResult expected = model.registerScan(scan, options);
  ASSERT_EQ(expected.status, RegistrationStatus::Registered) << expected.reason;

  std::ifstream in(s.packPath, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  for (const bool fromMemory : {false, true}) {
    SCOPED_TRACE(fromMemory ? "from memory" : "from its file");
    PlumbPack pack = nullptr;
    ASSERT_EQ(fromMemory ? plumbPackOpenMemory(bytes.data(), bytes.size(), "lab", &pack)
                         : plumbPackOpen(s.packPath.c_str(), &pack),
              PLUMB_OK)
        << plumbLastErrorMessage();
    size_t rooms = 0;
    ASSERT_EQ(plumbPackGetWorkspaceCount(pack, &rooms), PLUMB_OK);
    EXPECT_EQ(rooms, lab().prep.pack.workspaces.size());
    PlumbCapture capture = capturedSweep(s.sim.recording);
    PlumbResult result = nullptr;
    ASSERT_EQ(plumbRegister(pack, capture, nullptr, nullptr, nullptr, &result), PLUMB_OK)
        << plumbLastErrorMessage();
    const PlumbResultInfo info = infoOf(result);
    EXPECT_EQ(info.status, PLUMB_REGISTERED);
    EXPECT_EQ(info.workspace, expected.workspace);
    EXPECT_EQ(fromRowMajor(info.bim_from_world), expected.T_bim_from_world);
    EXPECT_EQ(info.score, expected.score);
    EXPECT_EQ(info.candidate_count, expected.candidates.size());
    const char* name = nullptr;
    ASSERT_EQ(plumbResultGetWorkspaceName(result, &name), PLUMB_OK);
    EXPECT_EQ(std::string(name), expected.workspaceName);
    PlumbCandidate best{};
    ASSERT_EQ(plumbResultGetCandidate(result, 0, &best), PLUMB_OK);
    EXPECT_EQ(best.workspace, expected.candidates.front().workspace);
    EXPECT_EQ(plumbResultGetCandidate(result, info.candidate_count, &best),
              PLUMB_ERROR_INVALID_ARGUMENT);
    // The capture's stages, then the engine's, with the same work.
    ASSERT_EQ(info.stage_count, expected.stages.size() + 2);
    PlumbStage stage{};
    ASSERT_EQ(plumbResultGetStage(result, 0, &stage), PLUMB_OK);
    EXPECT_STREQ(stage.name, "fuse");
    EXPECT_GT(stage.work[PLUMB_WORK_FUSED_PIXELS], 1000000u);
    ASSERT_EQ(plumbResultGetStage(result, 1, &stage), PLUMB_OK);
    EXPECT_STREQ(stage.name, "features");
    EXPECT_EQ(stage.work[PLUMB_WORK_DESCRIBED_POINTS], scan.work.counts[1]);
    for (std::size_t k = 0; k < expected.stages.size(); ++k) {
      ASSERT_EQ(plumbResultGetStage(result, k + 2, &stage), PLUMB_OK);
      EXPECT_EQ(stage.name, expected.stages[k].name);
      for (std::size_t w = 0; w < kWorkKinds; ++w)
        EXPECT_EQ(stage.work[w], expected.stages[k].work.counts[w]) << stage.name << " " << w;
    }
    plumbResultRelease(result);
    plumbCaptureRelease(capture);
    plumbPackRelease(pack);
  }
}

TEST(PlumbApi, SearchesNearAPriorAndInTheRoomItNames) {
  const LabSweep& s = labSweep();
  PlumbPack pack = nullptr;
  ASSERT_EQ(plumbPackOpen(s.packPath.c_str(), &pack), PLUMB_OK) << plumbLastErrorMessage();
  PlumbCapture capture = capturedSweep(s.sim.recording);
  // Near the truth moved 20 cm, as a walk's tracking would have it.
  PlumbPrior prior;
  plumbPriorInit(&prior);
  prior.has_pose = 1;
  Eigen::Matrix4d moved = s.sim.truth.T_bim_from_world;
  moved(0, 3) += 0.2;
  toRowMajor(moved, prior.bim_from_world);
  PlumbResult result = nullptr;
  ASSERT_EQ(plumbRegister(pack, capture, &prior, nullptr, nullptr, &result), PLUMB_OK)
      << plumbLastErrorMessage();
  PlumbResultInfo info = infoOf(result);
  EXPECT_EQ(info.status, PLUMB_REGISTERED);
  EXPECT_EQ(info.searched_near_prior, 1);
  EXPECT_NEAR(info.prior_moved_m, 0.2, 0.03);
  const Eigen::Matrix4d near = fromRowMajor(info.bim_from_world);
  EXPECT_LT(poseError(near, s.sim.truth.T_bim_from_world, Vec3d::Zero()).translationM, 0.05);
  plumbResultRelease(result);
  // Named another room, it searches that room alone and does not answer this one.
  plumbPriorInit(&prior);
  prior.workspace = 0;
  ASSERT_EQ(plumbRegister(pack, capture, &prior, nullptr, nullptr, &result), PLUMB_OK);
  info = infoOf(result);
  EXPECT_TRUE(info.status != PLUMB_REGISTERED || info.workspace == 0);
  EXPECT_NE(info.workspace, 3);
  plumbResultRelease(result);
  // A workspace the pack does not have is refused, and says so.
  prior.workspace = 999;
  EXPECT_EQ(plumbRegister(pack, capture, &prior, nullptr, nullptr, &result),
            PLUMB_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(result, nullptr);
  EXPECT_NE(std::string(plumbLastErrorMessage()).find("999"), std::string::npos);
  plumbCaptureRelease(capture);
  plumbPackRelease(pack);
}

TEST(PlumbApi, ACaptureOfPointsWithViewpointsRegisters) {
  // What a device gives as points (its own depth points, a scene mesh sampled): here the
  // sweep's fused points, one view per frame's sensor position.
  const LabSweep& s = labSweep();
  const FusedScan fused = fuseRecording(s.sim.recording);
  PlumbPack pack = nullptr;
  ASSERT_EQ(plumbPackOpen(s.packPath.c_str(), &pack), PLUMB_OK) << plumbLastErrorMessage();
  PlumbCapture capture = nullptr;
  ASSERT_EQ(plumbCaptureNew(nullptr, &capture), PLUMB_OK);
  ASSERT_EQ(plumbCaptureAddPoints(capture, fused.points.front().data(),
                                  fused.viewpoints.front().data(), fused.points.size()),
            PLUMB_OK)
      << plumbLastErrorMessage();
  PlumbResult result = nullptr;
  ASSERT_EQ(plumbRegister(pack, capture, nullptr, nullptr, nullptr, &result), PLUMB_OK)
      << plumbLastErrorMessage();
  const PlumbResultInfo info = infoOf(result);
  EXPECT_EQ(info.status, PLUMB_REGISTERED);
  EXPECT_EQ(info.workspace, 3);
  const PoseError e = poseError(fromRowMajor(info.bim_from_world), s.sim.truth.T_bim_from_world,
                                meanViewpoint(fused.viewpoints));
  EXPECT_LT(e.translationM, 0.02);
  EXPECT_LT(e.rotationDeg, 0.5);
  plumbResultRelease(result);
  plumbCaptureRelease(capture);
  plumbPackRelease(pack);
}

TEST(PlumbApi, AProgressFunctionCancelsAndTheSessionLogGetsTheCliRecord) {
  const LabSweep& s = labSweep();
  PlumbPack pack = nullptr;
  ASSERT_EQ(plumbPackOpen(s.packPath.c_str(), &pack), PLUMB_OK) << plumbLastErrorMessage();
  PlumbCapture capture = capturedSweep(s.sim.recording);
  int calls = 0;
  const PlumbProgressFunction stopAtThird = [](void* user, const char*, double) {
    return ++*static_cast<int*>(user) >= 3 ? 1 : 0;
  };
  PlumbResult result = nullptr;
  EXPECT_EQ(plumbRegister(pack, capture, nullptr, stopAtThird, &calls, &result),
            PLUMB_ERROR_CANCELLED);
  EXPECT_EQ(result, nullptr);
  EXPECT_EQ(calls, 3);
  ASSERT_EQ(plumbRegister(pack, capture, nullptr, nullptr, nullptr, &result), PLUMB_OK);
  const std::string logPath = s.dir.file(kSessionLogName);
  PlumbSessionLog log = nullptr;
  ASSERT_EQ(plumbSessionLogOpen(logPath.c_str(), &log), PLUMB_OK) << plumbLastErrorMessage();
  ASSERT_EQ(plumbSessionLogAppendResult(log, result), PLUMB_OK);
  plumbSessionLogRelease(log);
  const SessionLog read = readSessionLog(logPath);
  ASSERT_EQ(read.records.size(), 1u);
  nlohmann::json record = read.records.front();
  record.erase("time");
  RegistrationResult same;
  const PlumbResultInfo info = infoOf(result);
  same.status = RegistrationStatus(info.status);
  same.workspace = info.workspace;
  same.workspaceName = lab().prep.pack.workspaces[std::size_t(info.workspace)].name;
  same.T_bim_from_world = fromRowMajor(info.bim_from_world);
  same.fitness = info.fitness;
  same.inlierRmse = info.inlier_rmse_m;
  same.margin = info.margin;
  EXPECT_EQ(record, registrationRecord(same, "geometry"));
  plumbResultRelease(result);
  plumbCaptureRelease(capture);
  plumbPackRelease(pack);
}

TEST(PlumbApi, AWalkFedFrameByFrameAnswersAsRegisterWalkDoes) {
  const Model model = test::twinRoomsThroughADoorModel();
  const SitePreparation prep = prepareSite(model, PackParameters{});
  TempDir dir;
  const std::string packPath = dir.file("twins.plumbpack");
  writePackFile(prep.pack, packPath);
  const WalkOptions o = test::shortWalkOptions(int(prep.pack.workspaces.size()), 2);
  test::SimulatedWalk walk;
  test::simulate(model, prep.pack, o, walk);
  const RecordingReader reader(walk.folder());
  const int start = walk.truth.framePoses.front().workspace;

  RegistrationOptions options;
  options.prior.near = start;
  const PackFile file(packPath, registrationPackLoad(options));
  const RegistrationModel engine(file.pack(), options, &file);
  const WalkRegistration expected = registerWalk(reader, engine, options);
  ASSERT_GE(expected.accepted(), 2u);

  PlumbPack pack = nullptr;
  ASSERT_EQ(plumbPackOpen(packPath.c_str(), &pack), PLUMB_OK) << plumbLastErrorMessage();
  const Camera camera(reader.lut(), reader.rig2cam());
  PlumbPrior where;
  plumbPriorInit(&where);
  where.near_workspace = start;
  PlumbWalk w = nullptr;
  ASSERT_EQ(plumbWalkNew(pack, &camera.camera, &where, &w), PLUMB_OK) << plumbLastErrorMessage();
  for (std::size_t f = 0; f < reader.frameCount(); ++f) {
    const DepthFrame frame = reader.frame(f);
    const PlumbDepthFrame c = cFrame(frame);
    PlumbWalkUpdate update{};
    ASSERT_EQ(plumbWalkAddDepthFrame(w, &c, &update), PLUMB_OK) << plumbLastErrorMessage();
    ASSERT_EQ(update.has_pose != 0, expected.live(f).has_value()) << "frame " << f;
    if (update.has_pose) {
      EXPECT_EQ(fromRowMajor(update.bim_from_world), *expected.live(f)) << "frame " << f;
    }
  }
  PlumbWalkSummary summary{};
  ASSERT_EQ(plumbWalkFinish(w, &summary), PLUMB_OK);
  EXPECT_EQ(summary.frames, reader.frameCount());
  ASSERT_EQ(summary.attempts, expected.attempts.size());
  EXPECT_EQ(summary.accepted, expected.accepted());
  ASSERT_EQ(summary.rooms, expected.rooms.size());
  for (std::size_t k = 0; k < summary.attempts; ++k) {
    PlumbWalkAttempt a{};
    ASSERT_EQ(plumbWalkGetAttempt(w, k, &a), PLUMB_OK);
    EXPECT_EQ(a.frame, expected.attempts[k].frame);
    EXPECT_EQ(a.accepted != 0, expected.attempts[k].accepted);
    EXPECT_EQ(std::string(a.why), expected.attempts[k].why);
    EXPECT_EQ(fromRowMajor(a.bim_from_world), expected.attempts[k].T_bim_from_world);
  }
  for (std::size_t f = 0; f < summary.frames; f += 7) {
    int32_t has = 0;
    double pose[16];
    ASSERT_EQ(plumbWalkGetReviewPose(w, f, &has, pose), PLUMB_OK);
    ASSERT_EQ(has != 0, expected.review(f).has_value());
    if (has) {
      EXPECT_EQ(fromRowMajor(pose), *expected.review(f));
    }
  }
  PlumbRoomVisit room{};
  ASSERT_EQ(plumbWalkGetRoom(w, 0, &room), PLUMB_OK);
  EXPECT_EQ(room.workspace, expected.rooms.front().workspace);
  // No frame after the end; the log takes every attempt as the CLI writes it.
  const PlumbDepthFrame late = cFrame(reader.frame(0));
  EXPECT_EQ(plumbWalkAddDepthFrame(w, &late, nullptr), PLUMB_ERROR_INVALID_ARGUMENT);
  const std::string logPath = dir.file(kSessionLogName);
  PlumbSessionLog log = nullptr;
  ASSERT_EQ(plumbSessionLogOpen(logPath.c_str(), &log), PLUMB_OK);
  for (std::size_t k = 0; k < summary.attempts; ++k)
    ASSERT_EQ(plumbSessionLogAppendWalkAttempt(log, w, k), PLUMB_OK);
  plumbSessionLogRelease(log);
  const SessionLog read = readSessionLog(logPath);
  ASSERT_EQ(read.records.size(), expected.attempts.size());
  nlohmann::json first = read.records.front();
  first.erase("time");
  EXPECT_EQ(first, walkAttemptRecord(expected.attempts.front()));
  plumbWalkRelease(w);
  plumbPackRelease(pack);
}

}  // namespace
}  // namespace plumb
