// The headset engine registers recorded sweeps as the desktop CLI does on the host. Cross-built
// for ARM64 (preset arm64) it runs under qemu-user and is checked against the host's `plumb
// register` on the same pack and sweeps, which the host's CLI writes first: the engine a
// headset app links gives the host's answers. On the host it checks the engine called
// directly, as a device app calls it, against the CLI.
//
// The two are not bit for bit the same: the CPUs' maths libraries, Eigen's vector code and
// fused multiply-adds differ in the last bits, and the fused clouds agree to about 1e-7 of
// their extent. Most sweeps end in the same answer, to a tenth of a millimetre; a sweep at the
// edge of the search (its room's coarse fitness the lowest among the candidates) can end
// otherwise, as it would with a millimetre more sensor noise. So: the same clouds at every
// stage, the same answer and pose wherever both register, never a confident wrong answer, and
// at most one sweep in six answered otherwise. On each target the C API, as a device app calls
// it, gives the engine's answer to the bit.

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "headset/capture/RecordingReader.h"
#include "headset/capture/ScanFusion.h"
#include "headset/common/WorkCount.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/Decision.h"
#include "headset/registration/Registration.h"
#include "headset/registration/RegistrationFrames.h"
#include "headset/registration/ScanPreparation.h"
#include "plumb/plumb.h"

namespace plumb {
namespace {

const std::string kHostCli = PLUMB_HOST_CLI;
constexpr int kRooms[] = {1, 2, 4, 7, 9, 11};

std::string failedCommand;  ///< The first host command that failed, for the test's message.

/// Runs `command`, its output into `output`.
bool run(const std::string& command, const std::string& output = "/dev/null") {
  if (std::system((command + " > '" + output + "' 2>/dev/null").c_str()) == 0) return true;
  if (failedCommand.empty()) failedCommand = command;
  return false;
}

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

Eigen::Matrix4d rowMajorPose(const nlohmann::json& values) {
  Eigen::Matrix4d pose;
  for (int k = 0; k < 16; ++k) pose(k / 4, k % 4) = values.at(std::size_t(k)).get<double>();
  return pose;
}

std::unique_ptr<test::TempDir> generatedSite;  ///< Made once for the suite.

/// A small generated site (12 rooms) with six sweeps, each registered by the host's CLI; made
/// once for the suite.
class CrossTargetRegistration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(kHostCli)) return;
    generatedSite = std::make_unique<test::TempDir>();
    const std::string dir = generatedSite->path().string();
    const std::string cli = "'" + kHostCli + "'";
    bool made = run(cli + " synth apartment --rooms 12 --seed 3 -o '" + dir + "'") &&
                run(cli + " prepare '" + dir + "/model.glb' -o '" + dir + "/site.plumbpack'");
    for (int room : kRooms) {
      const std::string sweep = dir + "/sweep" + std::to_string(room);
      made = made &&
             run(cli + " simulate --model '" + dir + "/model.glb' --pack '" + dir +
                 "/site.plumbpack' --room " + std::to_string(room) + " --seed 4 -o '" + sweep +
                 "' -q") &&
             run(cli + " register --pack '" + dir + "/site.plumbpack' --session '" + sweep +
                     "' --threads 1 --json -q",
                 sweep + ".json");
    }
    if (!made) generatedSite.reset();
  }
  static void TearDownTestSuite() { generatedSite.reset(); }
};

/// Right: registered within 5 cm and 1 degree of the simulator's truth at the headset.
enum class Outcome { Right, Wrong, Refused };

Outcome outcomeOf(const std::string& status, const Eigen::Matrix4d& pose,
                  const Eigen::Matrix4d& truth, const Vec3d& headset) {
  if (status != "registered") return Outcome::Refused;
  const PoseError e = poseError(pose, truth, headset);
  return e.translationM < 0.05 && e.rotationDeg < 1.0 ? Outcome::Right : Outcome::Wrong;
}

using ApiPack = std::unique_ptr<PlumbPackObject, void (*)(PlumbPack)>;

ApiPack openedThroughTheCApi(const std::string& path) {
  PlumbPack pack = nullptr;
  EXPECT_EQ(plumbPackOpen(path.c_str(), &pack), PLUMB_OK) << plumbLastErrorMessage();
  return {pack, plumbPackRelease};
}

/// The sweep `reader` holds, fed frame by frame through the C API and registered against
/// `pack`: its pose (identity when a call fails).
Eigen::Matrix4d registeredThroughTheCApi(PlumbPack pack, const RecordingReader& reader) {
  std::vector<float> rays;
  for (const Eigen::Vector3f& ray : reader.lut())
    rays.insert(rays.end(), {ray.x(), ray.y(), ray.z()});
  PlumbDepthCamera camera{};
  camera.rays = rays.data();
  for (int k = 0; k < 16; ++k) camera.rig_to_camera[k] = reader.rig2cam()(k / 4, k % 4);
  PlumbCapture capture = nullptr;
  EXPECT_EQ(plumbCaptureNew(&camera, &capture), PLUMB_OK) << plumbLastErrorMessage();
  for (std::size_t f = 0; f < reader.frameCount(); ++f) {
    const DepthFrame frame = reader.frame(f);
    PlumbDepthFrame c{};
    c.timestamp = frame.timestamp;
    c.depth_mm = frame.depthMm.data();
    for (int k = 0; k < 16; ++k) c.rig_to_world[k] = frame.rig2world(k / 4, k % 4);
    EXPECT_EQ(plumbCaptureAddDepthFrame(capture, &c), PLUMB_OK) << plumbLastErrorMessage();
  }
  PlumbResult result = nullptr;
  EXPECT_EQ(plumbRegister(pack, capture, nullptr, nullptr, nullptr, &result), PLUMB_OK)
      << plumbLastErrorMessage();
  PlumbResultInfo info{};
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  if (plumbResultGetInfo(result, &info) == PLUMB_OK)
    for (int k = 0; k < 16; ++k) pose(k / 4, k % 4) = info.bim_from_world[k];
  plumbResultRelease(result);
  plumbCaptureRelease(capture);
  return pose;
}

TEST_F(CrossTargetRegistration, RegistersTheSweepsAsTheHostCliDoes) {
  if (!std::filesystem::exists(kHostCli))
    GTEST_SKIP() << "no host CLI at " << kHostCli << ": build the host first (cmake --preset ci)";
  ASSERT_TRUE(generatedSite) << "the host CLI could not write the site and its sweeps: "
                             << failedCommand;
  // One thread, as the host's registration ran: the same RANSAC draws in the same order.
  const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
  const RegistrationOptions options;
  const PackFile file(generatedSite->file("site.plumbpack"), registrationPackLoad(options));
  const RegistrationModel model(file.pack(), options, &file);
  const ApiPack api = openedThroughTheCApi(generatedSite->file("site.plumbpack"));
  int hostRight = 0, right = 0, answeredOtherwise = 0;
  for (int room : kRooms) {
    SCOPED_TRACE("sweep in workspace " + std::to_string(room));
    const std::string sweep = generatedSite->file("sweep" + std::to_string(room));
    const nlohmann::json host = readJson(sweep + ".json");
    const RecordingReader reader(sweep);
    const WorkTally beforeFuse = workSoFar();
    const FusedScan fused = fuseRecording(reader);
    const WorkTally fuseWork = workSoFar() - beforeFuse;
    const PreparedScan scan = prepareScan(fused, file.pack().parameters, options);
    const nlohmann::json& counts = host.at("scan");
    EXPECT_EQ(fused.points.size(), counts.at("fusedPoints").get<std::size_t>());
    EXPECT_NEAR(double(scan.base.points.size()), counts.at("basePoints").get<double>(), 2);
    EXPECT_NEAR(double(scan.fine.points.size()), counts.at("finePoints").get<double>(), 2);
    // The work counted is the CPU's to do, not the CPU's own: the same pixels fused, the same
    // points described.
    const nlohmann::json& work = host.at("workPerStage");
    EXPECT_EQ(fuseWork[Work::FusedPixels], work.at("fuse").at("fusedPixels").get<std::uint64_t>());
    EXPECT_NEAR(double(scan.work[Work::DescribedPoints]),
                work.at("features").at("describedPoints").get<double>(), 4);
    const RegistrationResult r = model.registerScan(scan, options);
    // A device app's path on this CPU, through the C API: the same answer to the bit.
    EXPECT_EQ(registeredThroughTheCApi(api.get(), reader), r.T_bim_from_world);

    const Eigen::Matrix4d truth =
        rowMajorPose(readJson(sweep + "/truth.json").at("T_bim_from_world"));
    const Eigen::Matrix4d hostPose = rowMajorPose(host.at("T_bim_from_world"));
    const std::string hostStatus = host.at("status").get<std::string>();
    const Outcome mine =
        outcomeOf(registrationStatusName(r.status), r.T_bim_from_world, truth, scan.headsetWorld);
    const Outcome theirs = outcomeOf(hostStatus, hostPose, truth, scan.headsetWorld);
    EXPECT_NE(mine, Outcome::Wrong) << "confidently wrong: " << r.workspaceName;
    hostRight += theirs == Outcome::Right;
    right += mine == Outcome::Right;
    if (registrationStatusName(r.status) != hostStatus || r.workspace != host.at("workspace")) {
      ++answeredOtherwise;
      continue;
    }
    if (r.status != RegistrationStatus::Registered) continue;
    const PoseError fromHost = poseError(r.T_bim_from_world, hostPose, scan.headsetWorld);
    EXPECT_LT(fromHost.translationM, 0.001) << "from the host's pose at the headset";
    EXPECT_LT(fromHost.rotationDeg, 0.01);
  }
  RecordProperty("host_right", hostRight);
  RecordProperty("right", right);
  RecordProperty("answered_otherwise", answeredOtherwise);
  std::printf("right: %d of %zu here, %d on the host; answered otherwise: %d\n", right,
              std::size(kRooms), hostRight, answeredOtherwise);
  EXPECT_LE(answeredOtherwise, 1);
  EXPECT_GE(right, hostRight - 1);
}

}  // namespace
}  // namespace plumb
