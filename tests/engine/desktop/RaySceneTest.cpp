#include <gtest/gtest.h>

#include "BoxModels.h"
#include "desktop/prep/ShellSampler.h"
#include "desktop/raycast/RayScene.h"

namespace plumb {
namespace {

Model unitBox() {
  ModelBuilder b;
  test::addBoxElement(b, "IfcBuildingElementProxy", "Box", {0, 0, 0}, {1, 1, 1});
  return b.build("box", "test");
}

TEST(RayScene, HitsFrontFacesFromOutsideAndBackFacesFromInside) {
  const Model model = unitBox();
  const RayScene scene(model.mesh);
  const Vec3f dir(1, 0, 0);
  const RayHit outside = scene.intersect(Vec3f(-2, 0.5f, 0.5f), dir);
  ASSERT_TRUE(outside.hit());
  EXPECT_NEAR(outside.distance, 2.0f, 1e-5f);
  EXPECT_TRUE(outside.frontFace(dir));
  const RayHit inside = scene.intersect(Vec3f(0.5f, 0.5f, 0.5f), dir);
  ASSERT_TRUE(inside.hit());
  EXPECT_NEAR(inside.distance, 0.5f, 1e-5f);
  EXPECT_FALSE(inside.frontFace(dir));
  EXPECT_FALSE(scene.intersect(Vec3f(-2, 3, 0.5f), dir).hit());
  EXPECT_FALSE(scene.intersect(Vec3f(-2, 0.5f, 0.5f), dir, 1.5f).hit());
}

TEST(RayScene, ShellSamplerCountsItsRaysAndKeepsEachFirstHitWhicheverWayItFaces) {
  const Model model = unitBox();
  const RayScene scene(model.mesh);
  PackParameters parameters;
  parameters.rays = 50;
  const std::vector<Vec3f> probes = {Vec3f(0.5f, 0.5f, 0.5f), Vec3f(-0.2f, 0.5f, 0.5f)};
  const ShellSamples shell = sampleShell(scene, probes, {1, 2}, parameters);
  EXPECT_EQ(scene.raysCast(), 100u);
  // Inside the box every ray's first hit is a face wound away from it, and is kept: a surface
  // is seen whichever way its triangles are wound (IFC exports wind some inward). From just
  // outside a face about a third to a half of the rays meet the box.
  std::size_t inside = 0, outside = 0;
  for (std::size_t k = 0; k < shell.points.size(); ++k) {
    const Vec3f& q = shell.points[k];
    EXPECT_TRUE((q.array() >= -1e-4f).all() && (q.array() <= 1 + 1e-4f).all());
    (shell.probes[k] == 0 ? inside : outside) += 1;
  }
  EXPECT_EQ(inside, 50u);
  EXPECT_GT(outside, 10u);
  EXPECT_LT(outside, 30u);
}

TEST(RayScene, OcclusionAndClosestPoint) {
  const Model model = unitBox();
  const RayScene scene(model.mesh);
  EXPECT_TRUE(scene.occluded(Vec3f(-1, 0.5f, 0.5f), Vec3f(1, 0, 0), 3.0f));
  EXPECT_FALSE(scene.occluded(Vec3f(-1, 0.5f, 0.5f), Vec3f(1, 0, 0), 0.9f));
  const ClosestPoint c = scene.closest(Vec3f(2, 0.5f, 0.5f));
  ASSERT_TRUE(c.found());
  EXPECT_NEAR(c.distance, 1.0f, 1e-5f);
  EXPECT_NEAR(c.point.x(), 1.0f, 1e-5f);
  EXPECT_FALSE(scene.closest(Vec3f(2, 0.5f, 0.5f), 0.5f).found());
  const ClosestPoint corner = scene.closest(Vec3f(2, 2, 2));
  EXPECT_NEAR(corner.distance, std::sqrt(3.0f), 1e-5f);
}

}  // namespace
}  // namespace plumb
