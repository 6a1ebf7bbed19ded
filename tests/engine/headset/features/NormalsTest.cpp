#include <gtest/gtest.h>

#include <random>

#include "headset/features/Normals.h"

namespace plumb {
namespace {

TEST(Normals, PlaneNormalsPointTowardTheViewpoint) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Vec3f> points, views;
  const Vec3f normal = Vec3f(0.3f, -0.2f, 1.0f).normalized();
  const Vec3f a = normal.unitOrthogonal(), b = normal.cross(a);
  for (int i = 0; i < 3000; ++i) {
    points.push_back(u(rng) * a + u(rng) * b);
    views.push_back(-2.0f * normal);  // the sensor is below the plane
  }
  const NormalEstimate est = estimateNormals(points, views, NormalOptions{0.15f, 30});
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(est.normals[i].dot(-normal), 1.0f, 1e-3f);
    EXPECT_LT(est.surfaceVariation[i], 1e-4f);
  }
}

TEST(Normals, CornersHaveHighSurfaceVariation) {
  std::vector<Vec3f> points, views;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      points.emplace_back(i * 0.02f, 0.0f, j * 0.02f);
      points.emplace_back(0.0f, i * 0.02f, j * 0.02f);
      points.emplace_back(i * 0.02f, j * 0.02f, 0.0f);
    }
  }
  views.assign(points.size(), Vec3f(1, 1, 1));
  const NormalEstimate est = estimateNormals(points, views, NormalOptions{0.06f, 30});
  float atCorner = 0, onFace = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].norm() < 0.01f) atCorner = std::max(atCorner, est.surfaceVariation[i]);
    if ((points[i] - Vec3f(0.2f, 0.0f, 0.2f)).norm() < 0.01f) onFace = est.surfaceVariation[i];
  }
  EXPECT_GT(atCorner, 0.075f);  // kept by the edge-aware step
  EXPECT_LT(onFace, 0.01f);
}

}  // namespace
}  // namespace plumb
