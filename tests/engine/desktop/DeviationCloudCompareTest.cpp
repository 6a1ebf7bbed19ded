// Signed point-to-model deviations against CloudCompare 2.11.3's C2M distances (the reference):
// on the same points and mesh the absolute distances agree within 1 mm, and so do the signs
// wherever the nearest-triangle rule is unambiguous. Per-element figures follow from them.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "BoxModels.h"
#include "TestSupport.h"
#include "desktop/deviation/PointDeviation.h"

namespace plumb {
namespace {

const char* kCloudCompare = "/usr/bin/CloudCompare";

/// Points near the model's surfaces (offsets of up to 8 cm either side) and a few in the open.
std::vector<Vec3f> samplePoints(const Model& model, std::size_t count) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0, 1), offset(-0.08f, 0.08f);
  std::vector<Vec3f> out;
  const TriangleMesh& m = model.mesh;
  while (out.size() < count) {
    const Triangle& t = m.triangles[rng() % m.triangles.size()];
    float a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3f& p0 = m.vertices[t[0]];
    const Vec3f e1 = m.vertices[t[1]] - p0, e2 = m.vertices[t[2]] - p0;
    out.push_back(p0 + a * e1 + b * e2 + offset(rng) * e1.cross(e2).normalized());
  }
  for (int k = 0; k < 50; ++k) out.emplace_back(8 * u(rng), 4 * u(rng), 2.7f * u(rng));
  return out;
}

TEST(Deviation, MatchesCloudCompareC2M) {
  if (!std::filesystem::exists(kCloudCompare))
    GTEST_SKIP() << "CloudCompare is not installed (Debian package cloudcompare)";
  const Model model = test::twoRoomModel(true);
  const std::vector<Vec3f> points = samplePoints(model, 3000);
  test::TempDir dir;
  {
    std::ofstream mesh(dir.file("mesh.obj")), cloud(dir.file("cloud.asc"));
    char line[128];
    for (const Vec3f& v : model.mesh.vertices) {
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
      mesh << line;
    }
    for (const Triangle& t : model.mesh.triangles)
      mesh << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    for (const Vec3f& p : points) {
      std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
      cloud << line;
    }
  }
  const std::string command = "cd '" + dir.path().string() + "' && QT_QPA_PLATFORM=offscreen " +
                              kCloudCompare +
                              " -SILENT -AUTO_SAVE OFF -C_EXPORT_FMT ASC -O cloud.asc -O mesh.obj"
                              " -C2M_DIST -SAVE_CLOUDS FILE out.asc > cc.log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0)
      << "CloudCompare failed; see its log in " << dir.path();
  std::vector<double> reference;
  {
    std::ifstream in(dir.file("out.asc"));
    for (std::string row; std::getline(in, row);) {
      std::istringstream fields(row);
      double x, y, z, d;
      if (fields >> x >> y >> z >> d) reference.push_back(d);
    }
  }
  ASSERT_EQ(reference.size(), points.size());

  const RayScene scene(model.mesh);
  DeviationOptions options;
  options.maxDistanceM = 100;  // CloudCompare measures every point
  const std::vector<PointDeviation> ours =
      pointDeviations(scene, model.triangleElement, points, options);
  std::size_t signsCompared = 0, signsAgree = 0, worst = 0;
  double worstDifference = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_NE(ours[i].triangle, kNoTriangle);
    const double difference = std::fabs(std::fabs(ours[i].signedM) - std::fabs(reference[i]));
    if (difference > worstDifference) worstDifference = difference, worst = i;
    if (ours[i].signDefined && std::fabs(reference[i]) > 1e-4) {
      ++signsCompared;
      signsAgree += (ours[i].signedM > 0) == (reference[i] > 0) ? 1 : 0;
    }
  }
  std::printf("worst |d| difference %.6f m (point %zu); signs compared %zu of %zu, agree %zu\n",
              worstDifference, worst, signsCompared, points.size(), signsAgree);
  EXPECT_LT(worstDifference, 0.001);
  // The boxes of the model overlap (walls stand on slabs), so many points are as near to a
  // face seen from the other side; the rest must agree.
  EXPECT_GT(signsCompared, points.size() * 6 / 10);
  EXPECT_EQ(signsAgree, signsCompared);
}

TEST(Deviation, ElementFiguresFollowFromThePoints) {
  const Model model = test::twoRoomModel(false);
  const RayScene scene(model.mesh);
  // Points 2 cm in front of the inside face of the south wall (y = 0, facing +y), and 3 cm
  // behind it, over its inner face.
  std::vector<Vec3f> points;
  const Vec3f origin = model.origin.cast<float>();  // the mesh is relative to it
  for (int i = 0; i < 40; ++i)
    points.push_back(Vec3f(0.5f + 0.075f * float(i), 0.02f, 1.0f) - origin);
  for (int i = 0; i < 10; ++i)
    points.push_back(Vec3f(0.5f + 0.3f * float(i), -0.03f, 1.5f) - origin);
  const std::vector<PointDeviation> d = pointDeviations(scene, model.triangleElement, points);
  std::uint32_t south = kNoElement;
  for (std::uint32_t e = 0; e < model.elements.size(); ++e)
    if (model.elements[e].name == "South") south = e;
  ASSERT_NE(south, kNoElement);
  for (std::size_t i = 0; i < 40; ++i) {
    EXPECT_EQ(d[i].element, south);
    EXPECT_NEAR(d[i].signedM, 0.02f, 1e-5f);  // in front: positive
  }
  const std::vector<ElementDeviation> figures = elementDeviations(d, model.elements.size());
  const ElementDeviation& s = figures[south];
  // The points behind the face lie inside the wall, 3 cm from the inner face and 17 cm from
  // the outer one: nearest is the inner face, from behind (negative).
  EXPECT_EQ(s.points, 50u);
  EXPECT_NEAR(s.medianAbsM, 0.02, 1e-5);
  EXPECT_NEAR(s.maxAbsM, 0.03, 1e-5);
  EXPECT_NEAR(s.biasM, (40 * 0.02 - 10 * 0.03) / 50.0, 1e-5);
  EXPECT_NEAR(s.meanAbsM, (40 * 0.02 + 10 * 0.03) / 50.0, 1e-5);
}

}  // namespace
}  // namespace plumb
