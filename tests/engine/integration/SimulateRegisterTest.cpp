// End to end with known ground truth: a generated lab is prepared into a pack, the simulated
// Long Throw sensor sweeps one of its rooms, and the headset engine fuses the recording and
// registers it against the pack.

#include <gtest/gtest.h>

#include "LabSite.h"
#include "TestSupport.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/raycast/RayScene.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/synth/BuildingSynth.h"
#include "headset/capture/ScanFusion.h"
#include "headset/registration/Registration.h"

namespace plumb {
namespace {

using Site = test::LabSite;
using test::lab;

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
  const double share = double(near) / double((fused.points.size() + 6) / 7);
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
                          int room, std::uint64_t seed) {
  SimulationOptions options;
  options.workspace = room;
  options.seed = seed;
  const Simulation sim = simulateSweep(model, pack, options);
  const FusedScan fused = fuseRecording(sim.recording);
  const PreparedScan scan = prepareScan(fused.points, fused.viewpoints, pack.parameters);
  Trial t;
  t.result = engine.registerScan(scan, RegistrationOptions{});
  t.translationM = (t.result.T_bim_from_world.topRightCorner<3, 1>() -
                    sim.truth.T_bim_from_world.topRightCorner<3, 1>())
                       .norm();
  t.rotationDeg = rotationDeg(t.result.T_bim_from_world, sim.truth.T_bim_from_world);
  std::printf(
      "room %d: %s workspace %d fitness %.3f score %.3f margin %.3f (%s) error %.3f m %.3f deg\n",
      room, registrationStatusName(t.result.status), t.result.workspace, t.result.fitness,
      t.result.score, t.result.margin, t.result.runnerUpKind.c_str(), t.translationM,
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

/// A closed, empty rectangular room: turned by 180 degrees it looks the same.
Model symmetricRoom() {
  ModelBuilder b;
  const double t = 0.2, h = 2.8, w = 6, d = 4;
  const auto box = [&](const char* type, const char* name, Vec3d lo, Vec3d hi) {
    ModelElement e;
    e.type = type;
    e.name = name;
    e.globalId = std::string("sym-") + name;
    const std::uint32_t id = b.addElement(e);
    const std::vector<Vec3d> v = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()},
                                  {lo.x(), hi.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                                  {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                                  {lo.x(), hi.y(), hi.z()}, {hi.x(), hi.y(), hi.z()}};
    b.addTriangles(id, v, {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                           2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5});
  };
  box("IfcSlab", "Floor", {-t, -t, -t}, {w + t, d + t, 0});
  box("IfcSlab", "Roof", {-t, -t, h}, {w + t, d + t, h + t});
  box("IfcWall", "South", {-t, -t, 0}, {w + t, 0, h});
  box("IfcWall", "North", {-t, d, 0}, {w + t, d + t, h});
  box("IfcWall", "West", {-t, 0, 0}, {0, d, h});
  box("IfcWall", "East", {w, 0, 0}, {w + t, d, h});
  return b.build("symmetric-room", "synthetic");
}

TEST(SimulateRegister, SymmetricRoomIsAmbiguous) {
  const Model model = symmetricRoom();
  const SitePreparation prep = prepareSite(model, PackParameters{});
  ASSERT_EQ(prep.pack.workspaces.size(), 1u);
  const RegistrationModel engine(prep.pack, RegistrationOptions{});
  for (std::uint64_t seed : {1u, 2u}) {
    const Trial t = simulateAndRegister(model, prep.pack, engine, 0, seed);
    EXPECT_NE(t.result.status, RegistrationStatus::Registered);
    EXPECT_EQ(t.result.runnerUpKind, "same room");
  }
}

}  // namespace
}  // namespace plumb
