#include "headset/spatial/VoxelDecimation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "headset/common/Error.h"

namespace plumb {

namespace {

using KeyedPoint = std::pair<std::uint64_t, std::uint32_t>;

/// Of the points [first, last) of one voxel, the one nearest their centroid (the first of
/// equals).
std::uint32_t nearestToCentroid(const std::vector<Vec3f>& points, const KeyedPoint* first,
                                const KeyedPoint* last) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const KeyedPoint* p = first; p != last; ++p) sum += points[p->second].cast<double>();
  const Vec3f centroid = (sum / double(last - first)).cast<float>();
  std::uint32_t best = first->second;
  float bestD2 = std::numeric_limits<float>::infinity();
  for (const KeyedPoint* p = first; p != last; ++p) {
    const float d2 = (points[p->second] - centroid).squaredNorm();
    if (d2 < bestD2) {
      bestD2 = d2;
      best = p->second;
    }
  }
  return best;
}

}  // namespace

std::vector<std::uint32_t> voxelDecimate(const std::vector<Vec3f>& points, float voxelM) {
  if (!(voxelM > 0.0f)) throw Error(ErrorCode::InvalidArgument, {}, "voxel size must be > 0");
  const std::size_t n = points.size();
  const float inv = 1.0f / voxelM;
  constexpr std::int64_t kBias = 1 << 20;
  std::vector<KeyedPoint> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3f c = points[i] * inv;
    const std::uint64_t key = (std::uint64_t(std::int64_t(std::floor(c.x())) + kBias) << 42) |
                              (std::uint64_t(std::int64_t(std::floor(c.y())) + kBias) << 21) |
                              std::uint64_t(std::int64_t(std::floor(c.z())) + kBias);
    keyed[i] = {key, std::uint32_t(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < n;) {
    std::size_t end = i + 1;
    while (end < n && keyed[end].first == keyed[i].first) ++end;
    kept.push_back(nearestToCentroid(points, keyed.data() + i, keyed.data() + end));
    i = end;
  }
  return kept;
}

}  // namespace plumb
