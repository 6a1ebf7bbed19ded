// The cell-by-cell nearest-triangle search of the deviation against Embree's point query
// (RayScene::closest), point by point: the same nearest distance and triangle, the same
// coincident-face flag, and nothing found beyond the limit, for points near the surfaces, far
// from them (beyond the cell lists' reach) and on them.

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <random>

#include "desktop/deviation/PointDeviation.h"
#include "desktop/raycast/TriangleDistance.h"
#include "desktop/synth/BuildingSynth.h"

namespace plumb {
namespace {

Model labModel(int rooms) {
  SynthOptions options;
  options.kind = SynthKind::Lab;
  options.rooms = rooms;
  return synthesizeBuilding(options).model;
}

/// The point at barycentric (a, b) of triangle `t` (folded into it), `offset` along its normal.
Vec3f pointNearTriangle(const TriangleMesh& mesh, std::size_t t, float a, float b, float offset) {
  if (a + b > 1) a = 1 - a, b = 1 - b;
  const Triangle& tri = mesh.triangles[t];
  const Vec3f& p0 = mesh.vertices[tri[0]];
  const Vec3f e1 = mesh.vertices[tri[1]] - p0, e2 = mesh.vertices[tri[2]] - p0;
  return p0 + a * e1 + b * e2 + offset * e1.cross(e2).normalized();
}

TEST(ClosestTriangles, AgreeWithTheEmbreeQueryPointByPoint) {
  const Model model = labModel(6);
  const RayScene scene(model.mesh);
  const TriangleMesh& mesh = model.mesh;
  std::mt19937 rng(17);
  std::uniform_int_distribution<std::size_t> pickTriangle(0, mesh.triangles.size() - 1);
  std::uniform_real_distribution<float> u(0, 1), near(-0.2f, 0.2f), far(-1.5f, 1.5f);
  std::vector<Vec3f> points;
  for (int k = 0; k < 60000; ++k) {
    const std::size_t t = pickTriangle(rng);
    const float a = u(rng), b = u(rng);
    const float offset = k % 10 == 0 ? far(rng) : k % 10 == 1 ? 0.0f : near(rng);
    points.push_back(pointNearTriangle(mesh, t, a, b, offset));
  }
  for (const float limit : {0.15f, 2.0f}) {
    const std::vector<ClosestPoint> cells = closestTriangles(scene, points, limit);
    std::size_t found = 0, ties = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const ClosestPoint embree = scene.closest(points[i], limit);
      ASSERT_EQ(cells[i].found(), embree.found()) << "point " << i << " limit " << limit;
      if (!embree.found()) continue;
      ++found;
      ASSERT_NEAR(cells[i].distance, embree.distance, 2e-5f) << "point " << i;
      // Another triangle as near (a shared edge, coincident faces) may be the one named.
      if (cells[i].triangle != embree.triangle) {
        const Triangle& t = mesh.triangles[cells[i].triangle];
        const Vec3f p = closestPointOnTriangle(points[i], mesh.vertices[t[0]], mesh.vertices[t[1]],
                                               mesh.vertices[t[2]]);
        EXPECT_NEAR((p - points[i]).norm(), embree.distance, kTieM) << "point " << i;
      }
      EXPECT_EQ(cells[i].opposedTie, embree.opposedTie) << "point " << i;
      ties += embree.opposedTie ? 1 : 0;
    }
    std::printf("limit %.2f m: %zu of %zu points found, %zu on coincident faces\n", limit, found,
                points.size(), ties);
    EXPECT_GT(found, points.size() / 2);
  }
}

// Where two triangles are as near (a shared edge, coincident faces), the one named must not
// depend on how the threads shared the work.
TEST(ClosestTriangles, NameTheSameTriangleAtAnyThreadCount) {
  const Model model = labModel(4);
  const RayScene scene(model.mesh);
  const TriangleMesh& mesh = model.mesh;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0, 1), offset(-0.1f, 0.1f);
  std::vector<Vec3f> points;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 20; ++k) {
      // On the edges as much as inside: there the nearest triangle is a tie.
      const float a = k % 2 == 0 ? 0.0f : u(rng), b = u(rng);
      points.push_back(pointNearTriangle(mesh, t, a, b, offset(rng)));
    }
  std::vector<ClosestPoint> one;
  {
    const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = closestTriangles(scene, points, 1.0f);
  }
  for (int run = 0; run < 3; ++run) {
    const std::vector<ClosestPoint> all = closestTriangles(scene, points, 1.0f);
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(all[i].triangle, one[i].triangle) << "point " << i << " run " << run;
      ASSERT_EQ(all[i].distance, one[i].distance) << "point " << i;
      ASSERT_EQ(all[i].opposedTie, one[i].opposedTie) << "point " << i;
    }
  }
}

}  // namespace
}  // namespace plumb
