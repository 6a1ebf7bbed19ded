#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "headset/spatial/VoxelDecimation.h"

namespace plumb {
namespace {

TEST(VoxelDecimation, KeepsOneRealPointPerOccupiedVoxel) {
  std::vector<Vec3f> points;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) points.emplace_back(i * 0.01f + 0.001f, j * 0.01f + 0.001f, 0.5f);
  }
  const float voxel = 0.1f;
  const std::vector<std::uint32_t> kept = voxelDecimate(points, voxel);
  EXPECT_EQ(kept.size(), 16u);  // a 0.4 m square over 0.1 m voxels
  std::set<std::tuple<int, int, int>> voxels;
  for (std::uint32_t k : kept) {
    ASSERT_LT(k, points.size());
    const Vec3f& p = points[k];
    voxels.insert({int(std::floor(p.x() / voxel)), int(std::floor(p.y() / voxel)),
                   int(std::floor(p.z() / voxel))});
  }
  EXPECT_EQ(voxels.size(), kept.size());
}

TEST(VoxelDecimation, CornerSamplesStayOnTheSurface) {
  // Points on two perpendicular planes meeting in a corner: the kept point of a voxel that
  // straddles the corner must still lie on one of the planes (a centroid would not).
  std::vector<Vec3f> points;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 30; ++j) {
      points.emplace_back(i * 0.005f, 0.0f, j * 0.005f);
      points.emplace_back(0.0f, i * 0.005f, j * 0.005f);
    }
  }
  for (std::uint32_t k : voxelDecimate(points, 0.075f)) {
    EXPECT_TRUE(points[k].x() == 0.0f || points[k].y() == 0.0f);
  }
  EXPECT_THROW(voxelDecimate(points, 0.0f), std::exception);
}

}  // namespace
}  // namespace plumb
