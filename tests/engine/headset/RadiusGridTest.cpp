#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

std::vector<Vec3f> randomPoints(std::size_t n, unsigned seed, float extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<Vec3f> points(n);
  for (Vec3f& p : points) p = Vec3f(u(rng), u(rng), u(rng));
  return points;
}

TEST(RadiusGrid, FindsExactlyThePointsWithinTheRadius) {
  const std::vector<Vec3f> points = randomPoints(5000, 1, 2.0f);
  for (float cell : {0.1f, 0.3f, 1.0f}) {
    const RadiusGrid grid(points, cell);
    const std::vector<Vec3f> queries = randomPoints(50, 2, 2.5f);
    std::vector<Neighbor> found;
    for (const Vec3f& q : queries) {
      for (float radius : {0.05f, 0.3f, 0.7f}) {
        grid.search(q, radius, 0, found);
        std::vector<std::uint32_t> expected;
        for (std::uint32_t i = 0; i < points.size(); ++i) {
          if ((points[i] - q).squaredNorm() <= radius * radius) expected.push_back(i);
        }
        std::vector<std::uint32_t> got;
        for (const Neighbor& nb : found) got.push_back(nb.index);
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, expected) << "cell " << cell << " radius " << radius;
      }
    }
  }
}

TEST(RadiusGrid, KeepsTheNearestWhenCapped) {
  const std::vector<Vec3f> points = randomPoints(2000, 3, 1.0f);
  const RadiusGrid grid(points, 0.2f);
  std::vector<Neighbor> capped, all;
  const Vec3f q(0.1f, -0.2f, 0.05f);
  grid.search(q, 0.5f, 10, capped);
  grid.search(q, 0.5f, 0, all);
  ASSERT_EQ(capped.size(), 10u);
  for (std::size_t i = 0; i < capped.size(); ++i) EXPECT_EQ(capped[i].index, all[i].index);
  for (std::size_t i = 1; i < all.size(); ++i)
    EXPECT_LE(all[i - 1].squaredDistance, all[i].squaredDistance);
}

}  // namespace
}  // namespace plumb

namespace plumb {
namespace {

TEST(RadiusGrid, AnyWithinAgreesWithBruteForce) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-2, 2);
  std::vector<Vec3f> points;
  for (int i = 0; i < 3000; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  for (float radius : {0.05f, 0.2f, 0.6f}) {
    const RadiusGrid grid(points, 0.2f);
    for (int q = 0; q < 500; ++q) {
      const Vec3f query(u(rng), u(rng), u(rng));
      bool brute = false;
      for (const Vec3f& p : points) brute = brute || (p - query).squaredNorm() <= radius * radius;
      EXPECT_EQ(grid.anyWithin(query, radius), brute) << radius;
    }
  }
}

}  // namespace
}  // namespace plumb

namespace plumb {
namespace {

// Points spread over a box too large for the occupied-cell bitmap are answered through the
// hash alone, as exactly as a compact set is with the bitmap.
TEST(RadiusGrid, AnswersExactlyWhereTheBoxIsTooLargeForTheBitmap) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<Vec3f> points;
  for (const Vec3f centre : {Vec3f(0, 0, 0), Vec3f(150, -120, 90)})
    for (int i = 0; i < 1500; ++i) points.push_back(centre + Vec3f(u(rng), u(rng), u(rng)));
  const RadiusGrid grid(points, 0.05f);  // (300 m / 5 cm)^3 cells in the box
  std::vector<Neighbor> found;
  for (const Vec3f centre : {Vec3f(0, 0, 0), Vec3f(150, -120, 90), Vec3f(75, -60, 45)}) {
    for (int q = 0; q < 300; ++q) {
      const Vec3f query = centre + 1.2f * Vec3f(u(rng), u(rng), u(rng));
      for (float radius : {0.03f, 0.1f}) {
        std::vector<std::uint32_t> expected;
        for (std::uint32_t i = 0; i < points.size(); ++i)
          if ((points[i] - query).squaredNorm() <= radius * radius) expected.push_back(i);
        EXPECT_EQ(grid.anyWithin(query, radius), !expected.empty());
        grid.search(query, radius, 0, found);
        std::vector<std::uint32_t> got;
        for (const Neighbor& nb : found) got.push_back(nb.index);
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, expected) << "radius " << radius;
      }
    }
  }
}

}  // namespace
}  // namespace plumb
