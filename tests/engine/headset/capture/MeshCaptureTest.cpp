// Mesh captures (MeshCapture.h): OBJ and PLY meshes as devices export them, read with every
// count and index checked; sensor paths; and a mesh sampled into points whose viewpoints are
// the path's positions, or in front of each triangle as its winding says.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "TestSupport.h"
#include "headset/capture/MeshCapture.h"
#include "headset/capture/ObjMesh.h"
#include "headset/capture/PlyMesh.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

/// The message of the Error `read` throws, with its code; "" when it throws none.
template <typename Read>
std::string refusal(Read&& read, ErrorCode expected) {
  try {
    read();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), expected) << e.what();
    return e.what();
  }
  return "";
}

TEST(ObjMesh, ReadsVerticesAndFacesInEveryFormTheDevicesWrite) {
  const TriangleMesh mesh = parseObjMesh(
      "# exported\r\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\n"
      "g wall\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4//1 -2//1 -1//1\n",
      "m.obj");
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[2], Vec3f(1, 1, 0));
  ASSERT_EQ(mesh.triangles.size(), 3u);  // the quad as two, and one more
  EXPECT_EQ(mesh.triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(mesh.triangles[2], (Triangle{0, 2, 3}));
}

TEST(ObjMesh, NamesTheFileAndTheLineOfWhatItCannotRead) {
  EXPECT_NE(refusal([] { parseObjMesh("v 0 0 0\nv 1 0\n", "scan.obj"); }, ErrorCode::FileUnreadable)
                .find("scan.obj: line 2"),
            std::string::npos);
  EXPECT_NE(refusal([] { parseObjMesh("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n", "scan.obj"); },
                    ErrorCode::FileUnreadable)
                .find("line 4: face corner '4' names no vertex of the 3 before it"),
            std::string::npos);
  EXPECT_NE(refusal([] { parseObjMesh("v 0 0 0\n", "scan.obj"); }, ErrorCode::FileUnreadable)
                .find("holds no faces"),
            std::string::npos);
}

std::string plyHeader(const std::string& format, std::size_t vertices, std::size_t faces) {
  return "ply\nformat " + format + " 1.0\ncomment from a headset\nelement vertex " +
         std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
         "element face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

template <typename T>
void put(std::string& out, T value, bool bigEndian) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (bigEndian)
    for (std::size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(raw[k], raw[sizeof(T) - 1 - k]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

std::string binaryQuad(bool bigEndian) {
  std::string ply = plyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian", 4, 1);
  const float corners[4][3] = {{0, 0, 0}, {2, 0, 0}, {2, 0, 3}, {0, 0, 3}};
  for (const auto& c : corners) {
    for (float v : c) put(ply, v, bigEndian);
    put(ply, std::uint8_t(200), bigEndian);
  }
  put(ply, std::uint8_t(4), bigEndian);
  for (std::int32_t i : {0, 1, 2, 3}) put(ply, i, bigEndian);
  return ply;
}

TEST(PlyMesh, ReadsAsciiAndBinaryOfEitherByteOrder) {
  const TriangleMesh ascii = parsePlyMesh(
      plyHeader("ascii", 4, 1) + "0 0 0 200\n2 0 0 200\n2 0 3 200\n0 0 3 200\n4 0 1 2 3\n", "a");
  for (const bool big : {false, true}) {
    SCOPED_TRACE(big ? "big-endian" : "little-endian");
    const TriangleMesh binary = parsePlyMesh(binaryQuad(big), "b.ply");
    EXPECT_EQ(binary.vertices, ascii.vertices);
    EXPECT_EQ(binary.triangles, ascii.triangles);
  }
  ASSERT_EQ(ascii.triangles.size(), 2u);
  EXPECT_EQ(ascii.vertices[2], Vec3f(2, 0, 3));
}

TEST(PlyMesh, RefusesAFileThatLiesAndNamesIt) {
  std::string cut = binaryQuad(false);
  cut.resize(cut.size() - 3);
  EXPECT_NE(refusal([&] { parsePlyMesh(cut, "cut.ply"); }, ErrorCode::Truncated).find("cut.ply"),
            std::string::npos);
  std::string lying = binaryQuad(false);
  lying.replace(lying.find("element vertex 4"), 16, "element vertex 4000000000");
  EXPECT_NE(refusal([&] { parsePlyMesh(lying, "lying.ply"); }, ErrorCode::Truncated)
                .find("more than the file's"),
            std::string::npos);
  std::string badIndex = binaryQuad(false);
  badIndex[badIndex.size() - 4] = 9;  // the last corner: vertex 9 of 4
  EXPECT_NE(refusal([&] { parsePlyMesh(badIndex, "i.ply"); }, ErrorCode::FileUnreadable)
                .find("face 0 names vertex 9 of 4"),
            std::string::npos);
  EXPECT_NE(refusal([] { parsePlyMesh("solid stl\n", "s.ply"); }, ErrorCode::FileUnreadable)
                .find("not a PLY file"),
            std::string::npos);
}

TEST(SensorPath, ReadsTimestampedPositions) {
  const std::vector<SensorSample> path = parseSensorPath(
      "# t,x,y,z\n133000000000000001,0.5,1.6,-2\n133000000000000002,0.6,1.6,-2\n", "mesh_path.txt");
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[0].timestamp, 133000000000000001ull);  // exactly: beyond a double's 2^53
  EXPECT_EQ(path[1].position, Vec3d(0.6, 1.6, -2));
  EXPECT_NE(refusal([] { parseSensorPath("1,2,3\n", "p.txt"); }, ErrorCode::FileUnreadable)
                .find("p.txt: line 1"),
            std::string::npos);
}

/// A 4 x 3 x 2.5 m box room, its walls wound to face inwards, as a device sees it from inside.
TriangleMesh boxRoom() {
  TriangleMesh m;
  const float x = 2, y = 1.25f, z = 1.5f;
  m.vertices = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z},
                {-x, -y, z},  {x, -y, z},  {x, y, z},  {-x, y, z}};
  // Each face counter-clockwise seen from the room's centre.
  const std::vector<std::vector<std::uint32_t>> faces = {{0, 1, 2, 3}, {5, 4, 7, 6}, {4, 0, 3, 7},
                                                         {1, 5, 6, 2}, {3, 2, 6, 7}, {4, 5, 1, 0}};
  for (const auto& f : faces) addPolygon(m, f);
  return m;
}

TEST(MeshCapture, SamplesTheMeshSeenFromItsPathOrFromInFrontOfItsFaces) {
  MeshCapture capture;
  capture.mesh = boxRoom();
  const FusedScan alone = fuseMeshCapture(capture);
  // The walls, floor and ceiling: 59 m2 at the fusion's 3.75 cm voxels.
  EXPECT_GT(alone.points.size(), 20000u);
  for (std::size_t i = 0; i < alone.points.size(); i += 97) {
    // In front of each face is inside the room.
    const Vec3f& v = alone.viewpoints[i];
    EXPECT_LT(std::abs(v.x()), 2.0f) << i;
    EXPECT_LT(std::abs(v.z()), 1.5f) << i;
  }
  capture.path = {{1, Vec3d(0.2, 0.3, 0.1)}, {2, Vec3d(0.25, 0.3, 0.1)}, {3, Vec3d(-0.8, 0.3, 0)}};
  const FusedScan seen = fuseMeshCapture(capture);
  // The same surface; the far corners are out of the sensor's 3.5 m from the path.
  EXPECT_NEAR(double(seen.points.size()), double(alone.points.size()),
              0.1 * double(alone.points.size()));
  for (const Vec3f& v : seen.viewpoints) {
    // The second position is within the path step of the first: two views, not three.
    const bool first = (v - Vec3f(0.2f, 0.3f, 0.1f)).norm() < 1e-6f;
    const bool last = (v - Vec3f(-0.8f, 0.3f, 0)).norm() < 1e-6f;
    ASSERT_TRUE(first || last) << v.transpose();
  }
  EXPECT_EQ(seen.framesUsed, 2u);
  // The same samples every run.
  EXPECT_EQ(fuseMeshCapture(capture).points, seen.points);
}

TEST(MeshCapture, ReadsAFolderAndSaysWhenItHoldsNoMesh) {
  const test::TempDir dir;
  EXPECT_EQ(meshCaptureFile(dir.path().string()), "");
  EXPECT_NE(refusal([&] { readMeshCapture(dir.path().string()); }, ErrorCode::FileNotFound)
                .find("holds neither a depth recording nor a mesh"),
            std::string::npos);
  std::ofstream(dir.file("mesh.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir.file("mesh_path.txt")) << "5,0,0,1\n";
  const MeshCapture capture = readMeshCapture(dir.path().string());
  EXPECT_EQ(capture.mesh.triangles.size(), 1u);
  ASSERT_EQ(capture.path.size(), 1u);
  EXPECT_EQ(capture.path[0].timestamp, 5u);
  std::ofstream(dir.file("mesh.ply")) << "ply\n";  // PLY first, and its error named
  EXPECT_NE(
      refusal([&] { readMeshCapture(dir.path().string()); }, ErrorCode::Truncated).find("mesh.ply"),
      std::string::npos);
}

}  // namespace
}  // namespace plumb
