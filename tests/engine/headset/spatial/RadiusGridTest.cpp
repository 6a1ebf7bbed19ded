#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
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

/// The indices of the points within `radius` of `query`, by testing every point.
std::vector<std::uint32_t> bruteForceWithin(const std::vector<Vec3f>& points, const Vec3f& query,
                                            float radius) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    if ((points[i] - query).squaredNorm() <= radius * radius) out.push_back(i);
  return out;
}

/// The same found by the grid, in index order.
std::vector<std::uint32_t> gridWithin(const RadiusGrid& grid, const Vec3f& query, float radius) {
  std::vector<Neighbor> found;
  grid.search(query, radius, 0, found);
  std::vector<std::uint32_t> out;
  out.reserve(found.size());
  for (const Neighbor& nb : found) out.push_back(nb.index);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RadiusGrid, FindsExactlyThePointsWithinTheRadius) {
  const std::vector<Vec3f> points = randomPoints(5000, 1, 2.0f);
  for (float cell : {0.1f, 0.3f, 1.0f}) {
    const RadiusGrid grid(points, cell);
    const std::vector<Vec3f> queries = randomPoints(50, 2, 2.5f);
    for (const Vec3f& q : queries) {
      for (float radius : {0.05f, 0.3f, 0.7f})
        EXPECT_EQ(gridWithin(grid, q, radius), bruteForceWithin(points, q, radius))
            << "cell " << cell << " radius " << radius;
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

TEST(RadiusGrid, AnyWithinAgreesWithBruteForce) {
  const std::vector<Vec3f> points = randomPoints(3000, 4, 2.0f);
  const std::vector<Vec3f> queries = randomPoints(500, 5, 2.0f);
  for (float radius : {0.05f, 0.2f, 0.6f}) {
    const RadiusGrid grid(points, 0.2f);
    for (const Vec3f& query : queries)
      EXPECT_EQ(grid.anyWithin(query, radius), !bruteForceWithin(points, query, radius).empty())
          << radius;
  }
}

// Points spread over a box too large for the occupied-cell bitmap are answered through the
// hash alone, as exactly as a compact set is with the bitmap.
TEST(RadiusGrid, AnswersExactlyWhereTheBoxIsTooLargeForTheBitmap) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<Vec3f> points;
  for (const Vec3f& centre : {Vec3f(0, 0, 0), Vec3f(150, -120, 90)})
    for (int i = 0; i < 1500; ++i) points.emplace_back(centre + Vec3f(u(rng), u(rng), u(rng)));
  const RadiusGrid grid(points, 0.05f);  // (300 m / 5 cm)^3 cells in the box
  EXPECT_FALSE(grid.ranked());
  for (const Vec3f& centre : {Vec3f(0, 0, 0), Vec3f(150, -120, 90), Vec3f(75, -60, 45)}) {
    for (int q = 0; q < 300; ++q) {
      const Vec3f query = centre + 1.2f * Vec3f(u(rng), u(rng), u(rng));
      for (float radius : {0.03f, 0.1f}) {
        const std::vector<std::uint32_t> expected = bruteForceWithin(points, query, radius);
        EXPECT_EQ(grid.anyWithin(query, radius), !expected.empty());
        EXPECT_EQ(gridWithin(grid, query, radius), expected) << "radius " << radius;
      }
    }
  }
}

/// The points within `radius` of `query` in the order a grid of `cell` visits them: cell by
/// cell (x, then y, then z, each from low to high), within a cell in index order.
std::vector<std::uint32_t> expectedVisits(const std::vector<Vec3f>& points, const Vec3f& query,
                                          float radius, float cell) {
  std::vector<std::uint32_t> out = bruteForceWithin(points, query, radius);
  const auto cellOf = [&](std::uint32_t i) {
    const Vec3f c = points[i] / cell;
    return std::array<int, 4>{int(std::floor(c.x())), int(std::floor(c.y())),
                              int(std::floor(c.z())), int(i)};
  };
  std::sort(out.begin(), out.end(),
            [&](std::uint32_t a, std::uint32_t b) { return cellOf(a) < cellOf(b); });
  return out;
}

// The ranked grid (a compact set) and the hashed one (a set too spread for the bitmap) visit
// the same points in the same order, so that sums over neighbours (normals, FPFH) do not depend
// on which one a cloud gets.
TEST(RadiusGrid, VisitsInTheSameOrderRankedOrHashed) {
  std::vector<Vec3f> compact = randomPoints(4000, 11, 1.0f);
  std::vector<Vec3f> spread = compact;
  spread.emplace_back(400.0f, 400.0f, 400.0f);  // (800 m / 5 cm)^3 cells: no bitmap
  const RadiusGrid ranked(compact, 0.05f), hashed(spread, 0.05f);
  ASSERT_TRUE(ranked.ranked());
  ASSERT_FALSE(hashed.ranked());
  for (const Vec3f& query : randomPoints(200, 12, 1.1f)) {
    for (float radius : {0.04f, 0.12f}) {
      std::vector<std::uint32_t> a, b;
      ranked.forEachWithin(query, radius, [&](std::uint32_t i, float) { a.push_back(i); });
      hashed.forEachWithin(query, radius, [&](std::uint32_t i, float) { b.push_back(i); });
      EXPECT_EQ(a, expectedVisits(compact, query, radius, 0.05f)) << radius;
      EXPECT_EQ(a, b) << radius;
    }
  }
}

// A ranked grid holds 4 bytes per occupied cell and 1.5 bits per cell of the box beside the
// points' own 16 bytes (their order and sorted copy), where a hash table at most half full
// took 32 to 64 bytes per occupied cell: for walls of 20,000 points in 5 cm cells over
// 6 x 4 x 3 m, 0.5 MB where the table alone took another 0.5 to 1 MB.
TEST(RadiusGrid, RankedGridIsCompact) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> x(0.0f, 6.0f), y(0.0f, 4.0f), z(0.0f, 3.0f);
  std::vector<Vec3f> walls;
  for (int i = 0; i < 20000; ++i) {
    switch (i % 3) {
      case 0:
        walls.emplace_back(x(rng), 0.0f, z(rng));
        break;
      case 1:
        walls.emplace_back(0.0f, y(rng), z(rng));
        break;
      default:
        walls.emplace_back(x(rng), y(rng), 0.0f);
        break;
    }
  }
  const RadiusGrid grid(walls, 0.05f);
  ASSERT_TRUE(grid.ranked());
  const std::size_t boxCells = std::size_t(121) * 81 * 61;
  EXPECT_LE(grid.memoryBytes(), 20 * walls.size() + boxCells * 3 / 16 + 64);
  EXPECT_GE(grid.memoryBytes(), 16 * walls.size() + boxCells / 8);
}

}  // namespace
}  // namespace plumb
