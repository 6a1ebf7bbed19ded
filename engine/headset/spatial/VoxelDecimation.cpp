#include "headset/spatial/VoxelDecimation.h"

#include <algorithm>
#include <cmath>

#include "headset/common/Error.h"

namespace plumb {

std::vector<std::uint32_t> voxelDecimate(const std::vector<Vec3f>& points, float voxelM) {
  if (!(voxelM > 0.0f)) throw Error(ErrorCode::InvalidArgument, {}, "voxel size must be > 0");
  const std::size_t n = points.size();
  const float inv = 1.0f / voxelM;
  constexpr std::int64_t kBias = 1 << 20;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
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
    std::size_t j = i;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    while (j < n && keyed[j].first == keyed[i].first)
      sum += points[keyed[j++].second].cast<double>();
    const Vec3f centroid = (sum / double(j - i)).cast<float>();
    std::uint32_t best = keyed[i].second;
    float bestD2 = (points[best] - centroid).squaredNorm();
    for (std::size_t k = i + 1; k < j; ++k) {
      const float d2 = (points[keyed[k].second] - centroid).squaredNorm();
      if (d2 < bestD2) {
        bestD2 = d2;
        best = keyed[k].second;
      }
    }
    kept.push_back(best);
    i = j;
  }
  return kept;
}

}  // namespace plumb
