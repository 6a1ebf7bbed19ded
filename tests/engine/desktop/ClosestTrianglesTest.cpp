// The cell-by-cell nearest-triangle search of the deviation against Embree's point query
// (RayScene::closest), point by point: the same nearest distance and triangle, the same
// coincident-face flag, and nothing found beyond the limit, for points near the surfaces, far
// from them (beyond the cell lists' reach) and on them.

#include <gtest/gtest.h>

#include <random>

#include "desktop/deviation/PointDeviation.h"
#include "desktop/raycast/TriangleDistance.h"
#include "desktop/synth/BuildingSynth.h"

namespace plumb {
namespace {

TEST(ClosestTriangles, AgreeWithTheEmbreeQueryPointByPoint) {
  SynthOptions options;
  options.kind = SynthKind::Lab;
  options.rooms = 6;
  const Model model = synthesizeBuilding(options).model;
  const RayScene scene(model.mesh);
  const TriangleMesh& mesh = model.mesh;
  std::mt19937 rng(17);
  std::uniform_int_distribution<std::size_t> pickTriangle(0, mesh.triangles.size() - 1);
  std::uniform_real_distribution<float> u(0, 1), near(-0.2f, 0.2f), far(-1.5f, 1.5f);
  std::vector<Vec3f> points;
  for (int k = 0; k < 60000; ++k) {
    const Triangle& t = mesh.triangles[pickTriangle(rng)];
    float a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3f& p0 = mesh.vertices[t[0]];
    const Vec3f e1 = mesh.vertices[t[1]] - p0, e2 = mesh.vertices[t[2]] - p0;
    const Vec3f n = e1.cross(e2).normalized();
    const float offset = k % 10 == 0 ? far(rng) : k % 10 == 1 ? 0.0f : near(rng);
    points.push_back(p0 + a * e1 + b * e2 + offset * n);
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

}  // namespace
}  // namespace plumb
