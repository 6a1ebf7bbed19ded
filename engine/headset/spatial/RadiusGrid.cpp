#include "headset/spatial/RadiusGrid.h"

#include <algorithm>
#include <cmath>

#include "headset/common/Error.h"

namespace plumb {

RadiusGrid::RadiusGrid(const std::vector<Vec3f>& points, float cellSizeM)
    : points_(points), cellSize_(cellSizeM), inverseCell_(1.0f / cellSizeM) {
  if (!(cellSizeM > 0.0f))
    throw Error(ErrorCode::InvalidArgument, {}, "grid cell size must be > 0");
  const std::size_t n = points.size();
  std::vector<std::uint64_t> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3f c = points[i] * inverseCell_;
    keys[i] = keyOf(int(std::floor(c.x())), int(std::floor(c.y())), int(std::floor(c.z())));
  }
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = std::uint32_t(i);
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  sorted_.resize(n);
  std::size_t cells = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sorted_[i] = points[order_[i]];
    if (i == 0 || keys[order_[i]] != keys[order_[i - 1]]) ++cells;
  }
  std::size_t capacity = 16;
  while (capacity < 2 * cells) capacity *= 2;
  slots_.assign(capacity, Slot{});
  mask_ = capacity - 1;
  for (std::size_t i = 0; i < n;) {
    const std::uint64_t key = keys[order_[i]];
    std::size_t j = i + 1;
    while (j < n && keys[order_[j]] == key) ++j;
    std::uint64_t h = (key * 0x9E3779B97F4A7C15ull) >> 20;
    while (slots_[h & mask_].key != kEmpty) ++h;
    slots_[h & mask_] = Slot{key, std::uint32_t(i), std::uint32_t(j)};
    i = j;
  }
}

void RadiusGrid::search(const Vec3f& query, float radiusM, std::size_t maxCount,
                        std::vector<Neighbor>& out) const {
  out.clear();
  forEachWithin(query, radiusM, [&](std::uint32_t index, float d2) { out.push_back({index, d2}); });
  const auto nearer = [](const Neighbor& a, const Neighbor& b) {
    return a.squaredDistance != b.squaredDistance ? a.squaredDistance < b.squaredDistance
                                                  : a.index < b.index;
  };
  if (maxCount > 0 && out.size() > maxCount) {
    std::nth_element(out.begin(), out.begin() + std::ptrdiff_t(maxCount), out.end(), nearer);
    out.resize(maxCount);
  }
  std::sort(out.begin(), out.end(), nearer);
}

}  // namespace plumb
