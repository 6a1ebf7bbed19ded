// The simulator's device mesh (DeviceMesh.h) is like a headset's spatial mapping, and the
// engine registers from it: on a lab sweep, triangles of a few centimetres facing the sensor's
// path, the holes and the lag it is made with, a mesh capture folder written and read back
// whole, and the sweep registered from its mesh in the right room within 2 cm.

#include <gtest/gtest.h>

#include <algorithm>

#include "LabSite.h"
#include "TestSupport.h"
#include "desktop/sim/DeviceMesh.h"
#include "headset/registration/Registration.h"
#include "headset/registration/ScanPreparation.h"

namespace plumb {
namespace {

using test::lab;

double areaOf(const TriangleMesh& m) {
  double area = 0;
  for (const Triangle& t : m.triangles)
    area += 0.5 * double((m.vertices[t[1]] - m.vertices[t[0]])
                             .cross(m.vertices[t[2]] - m.vertices[t[0]])
                             .norm());
  return area;
}

const Simulation& labSweep() {
  static const Simulation sweep =
      simulateSweep(lab().building.model, lab().prep.pack, test::sweepIn(3, 5));
  return sweep;
}

TEST(DeviceMesh, IsCoarseFacesThePathHasHolesAndLags) {
  const Recording& recording = labSweep().recording;
  const TriangleMesh mesh = deviceMeshOf(recording);
  ASSERT_GT(mesh.triangles.size(), 10000u);
  std::vector<double> edges;
  std::size_t facing = 0;
  const Vec3f head = recording.frames.front().rig2world.topRightCorner<3, 1>().cast<float>();
  for (const Triangle& t : mesh.triangles) {
    const Vec3f &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    edges.push_back(double((b - a).norm()));
    facing += (b - a).cross(c - a).dot(head - a) > 0 ? 1 : 0;
  }
  std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
  const double medianEdge = edges[edges.size() / 2];
  std::printf("%zu triangles, median edge %.1f cm, %.1f %% facing the head\n",
              mesh.triangles.size(), 100 * medianEdge,
              100.0 * double(facing) / double(mesh.triangles.size()));
  EXPECT_GT(medianEdge, 0.02);  // spatial mapping's 2 to 8 cm
  EXPECT_LT(medianEdge, 0.08);
  EXPECT_GT(double(facing), 0.95 * double(mesh.triangles.size()));

  DeviceMeshOptions whole;
  whole.holeShare = 0;
  const double holed = areaOf(mesh), closed = areaOf(deviceMeshOf(recording, whole));
  EXPECT_GT(1 - holed / closed, 0.02);
  EXPECT_LT(1 - holed / closed, 0.10);
  whole.lagS = 0;
  EXPECT_GT(areaOf(deviceMeshOf(recording, whole)), closed);  // the last second is not in it
}

TEST(DeviceMesh, ACaptureFolderIsWrittenAndReadBackWhole) {
  const test::TempDir dir;
  MeshCapture written{deviceMeshOf(labSweep().recording), sensorPathOf(labSweep().recording)};
  writeMeshCapture(dir.path().string(), written.mesh, written.path);
  const MeshCapture read = readMeshCapture(dir.path().string());
  EXPECT_EQ(read.mesh.vertices, written.mesh.vertices);
  EXPECT_EQ(read.mesh.triangles, written.mesh.triangles);
  ASSERT_EQ(read.path.size(), written.path.size());
  for (std::size_t k = 0; k < read.path.size(); ++k) {
    EXPECT_EQ(read.path[k].timestamp, written.path[k].timestamp);
    EXPECT_EQ(read.path[k].position, written.path[k].position);
  }
}

TEST(DeviceMesh, TheSweepRegistersFromItsMesh) {
  const Simulation& sweep = labSweep();
  const MeshCapture capture{deviceMeshOf(sweep.recording), sensorPathOf(sweep.recording)};
  const FusedScan fused = fuseMeshCapture(capture);
  const RegistrationOptions options;
  const RegistrationModel model(lab().prep.pack, options);
  const PreparedScan scan = prepareScan(fused, lab().prep.pack.parameters, options);
  const RegistrationResult r = model.registerScan(scan, options);
  ASSERT_EQ(r.status, RegistrationStatus::Registered) << r.reason;
  EXPECT_EQ(r.workspace, 3);
  const PoseError e =
      poseError(r.T_bim_from_world, sweep.truth.T_bim_from_world, scan.headsetWorld);
  EXPECT_LT(e.translationM, 0.02);
  EXPECT_LT(e.rotationDeg, 0.5);
}

}  // namespace
}  // namespace plumb
