// The measures that rank registration candidates: fitness within two distances in one pass, and
// coverage counted only over the model the sensor could see (in range, facing it, not hidden
// behind another surface) and, when asked, where the capture looked.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "headset/registration/Scoring.h"

namespace plumb {
namespace {

struct Surface {
  std::vector<Vec3f> points, normals;
  void face(const Vec3f& origin, const Vec3f& a, const Vec3f& b, const Vec3f& normal,
            float spacing) {
    const int na = int(a.norm() / spacing), nb = int(b.norm() / spacing);
    for (int i = 0; i <= na; ++i)
      for (int j = 0; j <= nb; ++j) {
        points.emplace_back(origin + a * (float(i) / float(na)) + b * (float(j) / float(nb)));
        normals.push_back(normal);
      }
  }
};

/// A 6 x 4 x 2.8 m room, normals inward, with a free-standing partition at x = 3 (both faces)
/// from y = 0 to 3: behind it, seen from x = 1.5, lies a part of the room the sensor cannot see.
Surface partitionedRoom() {
  Surface s;
  const float d = 0.075f;
  s.face({0, 0, 0}, {6, 0, 0}, {0, 4, 0}, {0, 0, 1}, d);
  s.face({0, 0, 2.8f}, {6, 0, 0}, {0, 4, 0}, {0, 0, -1}, d);
  s.face({0, 0, 0}, {6, 0, 0}, {0, 0, 2.8f}, {0, 1, 0}, d);
  s.face({0, 4, 0}, {6, 0, 0}, {0, 0, 2.8f}, {0, -1, 0}, d);
  s.face({0, 0, 0}, {0, 4, 0}, {0, 0, 2.8f}, {1, 0, 0}, d);
  s.face({6, 0, 0}, {0, 4, 0}, {0, 0, 2.8f}, {-1, 0, 0}, d);
  s.face({2.95f, 0, 0}, {0, 3, 0}, {0, 0, 2.8f}, {-1, 0, 0}, d);
  s.face({3.05f, 0, 0}, {0, 3, 0}, {0, 0, 2.8f}, {1, 0, 0}, d);
  return s;
}

TEST(Scoring, FitnessCountsBothDistancesInOnePass) {
  const Surface room = partitionedRoom();
  const RadiusGrid grid(room.points, 0.1f);
  // Floor samples raised by 2 cm: inside 10 cm, outside the tight 1 cm.
  std::vector<Vec3f> scan;
  for (std::size_t i = 0; i < room.points.size() && scan.size() < 100; i += 7)
    if (room.points[i].z() == 0.0f) scan.emplace_back(room.points[i] + Vec3f(0, 0, 0.02f));
  ASSERT_EQ(scan.size(), 100u);
  const SurfaceCloud model{room.points, room.normals, grid};
  const Fitness fit = fitnessOf(scan, Eigen::Matrix4f::Identity(), model, 0.1f, {0.1f, 0.01f});
  EXPECT_DOUBLE_EQ(fit.share, 1.0);
  EXPECT_DOUBLE_EQ(fit.tightShare, 0.0);
  EXPECT_NEAR(fit.rmse, 0.02, 1e-4);
  Eigen::Matrix4f lifted = Eigen::Matrix4f::Identity();
  lifted(2, 3) = -0.02f;  // moved back onto the floor
  EXPECT_DOUBLE_EQ(fitnessOf(scan, lifted, model, 0.1f, {0.1f, 0.01f}).tightShare, 1.0);
  // On the floor between its samples (7.5 cm apart), away from the walls: 5.3 cm from the
  // nearest, more than the tight distance, yet on the surface.
  std::vector<Vec3f> inner;
  for (const Vec3f& p : room.points)
    if (p.z() == 0.0f && p.x() > 1 && p.x() < 2.5f && p.y() > 1 && p.y() < 3) inner.push_back(p);
  Eigen::Matrix4f between = Eigen::Matrix4f::Identity();
  between(0, 3) = between(1, 3) = 0.0375f;
  const Fitness shifted = fitnessOf(inner, between, model, 0.1f, {0.1f, 0.01f});
  EXPECT_GT(shifted.rmse, 0.03);
  EXPECT_DOUBLE_EQ(shifted.tightShare, 1.0);
}

TEST(Scoring, ExclusiveSupportIsWhereTwoPosesDisagree) {
  const Surface room = partitionedRoom();
  const RadiusGrid grid(room.points, 0.1f);
  const std::vector<Vec3f> scan = stridedSubset(room.points, 4000);
  // Half a turn about the room's centre puts every wall on a wall; the partition (y 0-3 m at
  // x = 3) lands at y 1-4 m.
  Eigen::Matrix4f turned = Eigen::Matrix4f::Identity();
  turned.topLeftCorner<3, 3>() = Eigen::AngleAxisf(float(M_PI), Vec3f::UnitZ()).toRotationMatrix();
  turned.topRightCorner<3, 1>() = Vec3f(6, 4, 0);
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  // Its part from 0.1 to 0.9 m, off the floor and ceiling, lies on nothing turned; its points
  // within 5 cm of the wall at y = 0 or of y = 1 m land near a surface.
  auto shareOfPartition = [&](float fromY, float toY, float marginZ) {
    std::size_t n = 0;
    for (const Vec3f& p : scan)
      n += std::fabs(p.x() - 3.0f) < 0.1f && p.y() > fromY && p.y() < toY && p.z() > marginZ &&
                   p.z() < 2.8f - marginZ
               ? 1
               : 0;
    return double(n) / double(scan.size());
  };
  const ExclusiveSupport e = exclusiveSupport(scan, identity, grid, turned, grid, 0.05f);
  EXPECT_GT(e.firstOnly, shareOfPartition(0.1f, 0.9f, 0.1f));
  EXPECT_LT(e.firstOnly, shareOfPartition(-0.1f, 1.1f, -0.1f));
  EXPECT_DOUBLE_EQ(e.secondOnly, 0.0);
  const ExclusiveSupport reversed = exclusiveSupport(scan, turned, grid, identity, grid, 0.05f);
  EXPECT_DOUBLE_EQ(reversed.firstOnly, e.secondOnly);
  EXPECT_DOUBLE_EQ(reversed.secondOnly, e.firstOnly);
  // The same pose twice disagrees nowhere.
  const ExclusiveSupport same = exclusiveSupport(scan, identity, grid, identity, grid, 0.05f);
  EXPECT_DOUBLE_EQ(same.firstOnly + same.secondOnly, 0.0);
}

TEST(Scoring, CoverageCountsOnlyWhatTheSensorCouldSee) {
  const Surface room = partitionedRoom();
  const RadiusGrid modelGrid(room.points, 0.1125f);
  const SurfaceCloud model{room.points, room.normals, modelGrid};
  const Vec3f sensor(1.5f, 2.0f, 1.6f);
  // What a perfect scan from `sensor` shows: the model points with a clear line of sight
  // (found by marching each line densely, independently of the function under test).
  std::vector<Vec3f> scan;
  std::size_t hidden = 0;
  for (std::size_t i = 0; i < room.points.size(); ++i) {
    const Vec3f& q = room.points[i];
    if ((q - sensor).norm() > 3.5f || room.normals[i].dot(sensor - q) <= 0) continue;
    // The partition hides whatever lies beyond x = 3 for lines crossing it below y = 3.
    bool blocked = false;
    if (q.x() > 3.1f) {
      const float t = (2.95f - sensor.x()) / (q.x() - sensor.x());
      const Vec3f at = sensor + t * (q - sensor);
      blocked = at.y() >= 0 && at.y() <= 3.0f && at.z() >= 0 && at.z() <= 2.8f;
    }
    if (blocked)
      ++hidden;
    else
      scan.push_back(q);
  }
  ASSERT_GT(hidden, 500u) << "the partition should hide part of the room";
  const RadiusGrid scanGrid(scan, 0.0375f);
  SightLineOptions lines;
  const double full = visibleCoverage(model, scanGrid, Eigen::Matrix4f::Identity(), sensor, 3.5f,
                                      {0.1f, 0.0375f}, 4000, lines);
  EXPECT_GT(full, 0.97) << "the hidden part must not count as missed";

  // A scan missing the far wall's visible part covers less, by about that part's share.
  std::vector<Vec3f> partial;
  for (const Vec3f& p : scan)
    if (p.y() > 0.01f) partial.push_back(p);
  const RadiusGrid partialGrid(partial, 0.0375f);
  const double less = visibleCoverage(model, partialGrid, Eigen::Matrix4f::Identity(), sensor, 3.5f,
                                      {0.1f, 0.0375f}, 4000, lines);
  EXPECT_LT(less, full - 0.05);
  EXPECT_GT(less, 0.3);

  // The same scan without that wall, from a capture that did not look at it: where it did not
  // look does not count, and it covers nearly as much as the full scan did (not all: the
  // 10-degree bins along the wall's edges hold floor and side-wall points, so they count as
  // looked at, and their wall points as missed). Looking there and seeing something else still
  // counts as missed.
  const ViewedDirections lookedAway(partial, sensor);
  const double whereLooked =
      visibleCoverage(model, partialGrid, Eigen::Matrix4f::Identity(), sensor, 3.5f,
                      {0.1f, 0.0375f}, 4000, lines, &lookedAway);
  std::printf("coverage: full %.3f, half scan %.3f, half scan where it looked %.3f\n", full, less,
              whereLooked);
  EXPECT_GT(whereLooked, less + 0.05);
  EXPECT_GT(whereLooked, 0.9);
  const ViewedDirections everywhere(scan, sensor);
  EXPECT_NEAR(visibleCoverage(model, partialGrid, Eigen::Matrix4f::Identity(), sensor, 3.5f,
                              {0.1f, 0.0375f}, 4000, lines, &everywhere),
              less, 0.02);
}

TEST(Scoring, ViewedDirectionsAreTheBinsTheScanFills) {
  // Points on a ring around the headset, only toward +x (azimuth within 40 degrees), level.
  std::vector<Vec3f> points;
  const Vec3f headset(1, 2, 1.6f);
  for (int k = -40; k <= 40; ++k)
    for (int r = 0; r < 5; ++r) {
      const float a = float(k) * float(M_PI) / 180.0f;
      points.emplace_back(headset + (2.0f + 0.1f * float(r)) * Vec3f(std::cos(a), std::sin(a), 0));
    }
  const ViewedDirections viewed(points, headset);
  EXPECT_TRUE(viewed.contains({1, 0, 0}));
  EXPECT_TRUE(viewed.contains({1, 0.5f, 0.05f}));
  EXPECT_FALSE(viewed.contains({-1, 0, 0}));  // behind
  EXPECT_FALSE(viewed.contains({0, 1, 0}));   // 90 degrees to the left
  EXPECT_FALSE(viewed.contains({1, 0, 1}));   // 45 degrees up
  EXPECT_FALSE(viewed.contains({0, 0, 0}));
  // Eight or nine 10-degree azimuth bins of one elevation band: under 3 % of the sphere.
  EXPECT_GT(viewed.solidAngleShare(), 0.0);
  EXPECT_LT(viewed.solidAngleShare(), 0.03);
}

}  // namespace
}  // namespace plumb

namespace plumb {
namespace {

// A crate in front of the wall hides part of it: with the scan's depth map, that part is
// hidden, not missed, and the coverage of the true pose stays whole. A wall the scan sees
// through (nothing in front, the room beyond instead) still counts as missed.
TEST(Scoring, AWallHiddenBehindACrateIsNotCountedAsUnseen) {
  Surface wall;  // 4 x 2.5 m at x = 3, facing the sensor at the origin
  wall.face({3, -2, 0}, {0, 4, 0}, {0, 0, 2.5f}, {-1, 0, 0}, 0.075f);
  const RadiusGrid wallGrid(wall.points, 0.1125f);
  const SurfaceCloud model{wall.points, wall.normals, wallGrid};
  const Vec3f sensor(0, 0, 1.6f);
  // The crate's front, 0.8 x 0.8 m at x = 2 (y in [-0.4, 0.4], z in [0.8, 1.6]), hides a part
  // of the wall from the sensor; that part is not in the scan.
  const auto behindCrate = [&](const Vec3f& q) {
    const float t = (2.0f - sensor.x()) / (q.x() - sensor.x());
    const Vec3f at = sensor + t * (q - sensor);
    return std::fabs(at.y()) <= 0.4f && at.z() >= 0.8f && at.z() <= 1.6f;
  };
  std::vector<Vec3f> scan, seeThrough;
  for (const Vec3f& q : wall.points) {
    if (!behindCrate(q)) scan.push_back(q);
    seeThrough.push_back(behindCrate(q) ? Vec3f(q.x() + 2.0f, q.y(), q.z()) : q);
  }
  Surface crate;
  crate.face({2, -0.4f, 0.8f}, {0, 0.8f, 0}, {0, 0, 0.8f}, {-1, 0, 0}, 0.075f);
  const std::size_t hidden = wall.points.size() - scan.size();
  ASSERT_GT(hidden, 50u);
  scan.insert(scan.end(), crate.points.begin(), crate.points.end());
  const RadiusGrid scanGrid(scan, 0.0375f), seeThroughGrid(seeThrough, 0.0375f);
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  const SurfaceTolerance shown{0.1f, 0.0375f};
  const double without = visibleCoverage(model, scanGrid, identity, sensor, 5.0f, shown, 4000);
  const ScanDepthMap depths(scan, sensor, 0.075f, 0.15f);
  const double with =
      visibleCoverage(model, scanGrid, identity, sensor, 5.0f, shown, 4000, {}, nullptr, &depths);
  const ScanDepthMap beyond(seeThrough, sensor, 0.075f, 0.15f);
  const double seenThrough = visibleCoverage(model, seeThroughGrid, identity, sensor, 5.0f, shown,
                                             4000, {}, nullptr, &beyond);
  std::printf("coverage with a crate: %.3f counting the hidden part, %.3f not; seen through %.3f\n",
              without, with, seenThrough);
  // Counted, the hidden part is missed (but for its rim, shown by the points beside it).
  const double hiddenShare = double(hidden) / double(wall.points.size());
  EXPECT_LT(without, 1.0 - 0.5 * hiddenShare);
  EXPECT_GT(with, 0.98);
  EXPECT_DOUBLE_EQ(seenThrough, without);
}

}  // namespace
}  // namespace plumb
