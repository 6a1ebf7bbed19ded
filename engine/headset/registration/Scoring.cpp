#include "headset/registration/Scoring.h"

#include <algorithm>
#include <cmath>

namespace plumb {

Vec3f transformPoint(const Eigen::Matrix4f& m, const Vec3f& p) {
  return m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>();
}

double shareWithin(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                   const RadiusGrid& grid, float distanceM) {
  if (points.empty()) return 0.0;
  std::size_t inliers = 0;
  for (const Vec3f& p : points)
    inliers += grid.anyWithin(transformPoint(pose, p), distanceM) ? 1 : 0;
  return double(inliers) / double(points.size());
}

std::pair<double, double> fitnessOf(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                                    const RadiusGrid& grid, float distanceM) {
  if (points.empty()) return {0.0, 0.0};
  std::size_t inliers = 0;
  double squared = 0;
  const float r2 = distanceM * distanceM;
  for (const Vec3f& p : points) {
    float best = r2;
    bool found = false;
    grid.forEachWithin(transformPoint(pose, p), distanceM, [&](std::uint32_t, float d2) {
      if (d2 < best) {
        best = d2;
        found = true;
      }
    });
    if (found) {
      ++inliers;
      squared += best;
    }
  }
  return {double(inliers) / double(points.size()),
          inliers ? std::sqrt(squared / double(inliers)) : 0.0};
}

double coverageOf(const std::vector<Vec3f>& modelPoints, const RadiusGrid& scanGrid,
                  const Vec3f& centre, float gateM, float distanceM) {
  std::size_t expected = 0, seen = 0;
  const float g2 = gateM * gateM;
  for (const Vec3f& q : modelPoints) {
    const float dx = q.x() - centre.x(), dy = q.y() - centre.y();
    if (dx * dx + dy * dy > g2) continue;
    ++expected;
    seen += scanGrid.anyWithin(q, distanceM) ? 1 : 0;
  }
  return expected ? double(seen) / double(expected) : 0.0;
}

std::vector<Vec3f> stridedSubset(const std::vector<Vec3f>& points, int count) {
  const std::size_t stride =
      std::max<std::size_t>(1, points.size() / std::size_t(std::max(1, count)));
  std::vector<Vec3f> out;
  out.reserve(points.size() / stride + 1);
  for (std::size_t i = 0; i < points.size(); i += stride) out.push_back(points[i]);
  return out;
}

}  // namespace plumb
