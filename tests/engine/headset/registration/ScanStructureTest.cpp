// Whether a scan's surfaces can fix a pose in plan: one wall or a corridor cannot, a corner
// can; the direction the scan could slide in is along the walls; and a refused scan of too
// little structure is told to scan the corners.

#include <gtest/gtest.h>

#include <cmath>

#include "headset/registration/ScanStructure.h"

namespace plumb {
namespace {

/// `count` normals facing `headingDeg` in plan (from +X, counter-clockwise).
void facing(std::vector<Vec3f>& normals, double headingDeg, int count) {
  const double a = headingDeg * M_PI / 180.0;
  for (int i = 0; i < count; ++i) normals.emplace_back(float(std::cos(a)), float(std::sin(a)), 0);
}

void level(std::vector<Vec3f>& normals, int count) {
  for (int i = 0; i < count; ++i) normals.emplace_back(0, 0, 1);
}

TEST(ScanStructure, OneWallAndTheFloorCannotFixThePoseAlongTheWall) {
  std::vector<Vec3f> normals;
  facing(normals, 30, 400);  // a wall whose normal points 30 degrees from +X
  level(normals, 600);
  const PlanStructure s = planStructure(normals);
  EXPECT_NEAR(s.weakestShare, 0.0, 1e-6);
  EXPECT_NEAR(s.slideHeadingDeg, 120.0, 1e-3);  // along the wall
  EXPECT_EQ(structureGuidance(s, 0.05),
            "too little structure: scan the corners, where two walls meet");
}

TEST(ScanStructure, ACorridorsTwoParallelWallsSlideAlongIt) {
  std::vector<Vec3f> normals;
  facing(normals, 90, 300);
  facing(normals, 270, 300);
  facing(normals, 0, 6);  // the end of the corridor, barely seen
  level(normals, 394);
  const PlanStructure s = planStructure(normals);
  EXPECT_NEAR(s.weakestShare, 0.006, 1e-6);
  EXPECT_NEAR(s.slideHeadingDeg, 0.0, 1e-3);
  EXPECT_FALSE(structureGuidance(s, 0.05).empty());
}

TEST(ScanStructure, ACornerFixesBothAxes) {
  std::vector<Vec3f> normals;
  facing(normals, 0, 250);
  facing(normals, 90, 150);
  level(normals, 600);
  const PlanStructure s = planStructure(normals);
  EXPECT_NEAR(s.weakestShare, 0.15, 1e-6);
  EXPECT_NEAR(s.slideHeadingDeg, 90.0, 1e-3);  // the less-seen wall fixes the other axis
  EXPECT_EQ(structureGuidance(s, 0.05), "");
  EXPECT_EQ(planStructure({}).weakestShare, 0.0);
}

}  // namespace
}  // namespace plumb
