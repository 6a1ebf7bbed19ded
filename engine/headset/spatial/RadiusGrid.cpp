#include "headset/spatial/RadiusGrid.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "headset/common/Error.h"

namespace plumb {

RadiusGrid::RadiusGrid(const std::vector<Vec3f>& points, float cellSizeM)
    : points_(points), cellSize_(cellSizeM), inverseCell_(1.0f / cellSizeM) {
  if (!(cellSizeM > 0.0f))
    throw Error(ErrorCode::InvalidArgument, {}, "grid cell size must be > 0");
  const std::size_t n = points.size();
  const std::vector<std::uint64_t> keys = cellKeys(points);
  // Grouped by cell, each cell's points in their order in `points`: a query visits the cells
  // in the same order either way, so ranked and hashed grids give the same visits.
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = std::uint32_t(i);
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  sorted_.resize(n);
  for (std::size_t i = 0; i < n; ++i) sorted_[i] = points[order_[i]];
  if (ranked())
    buildRanks(keys);
  else
    buildSlots(keys);
}

std::vector<std::uint64_t> RadiusGrid::cellKeys(const std::vector<Vec3f>& points) {
  const std::size_t n = points.size();
  std::vector<std::array<int, 3>> cellOf(n);
  int low[3] = {0, 0, 0}, high[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3f c = points[i] * inverseCell_;
    cellOf[i] = {int(std::floor(c.x())), int(std::floor(c.y())), int(std::floor(c.z()))};
    for (int a = 0; a < 3; ++a) {
      low[a] = i == 0 ? cellOf[i][a] : std::min(low[a], cellOf[i][a]);
      high[a] = i == 0 ? cellOf[i][a] : std::max(high[a], cellOf[i][a]);
    }
  }
  // Ranked up to 2^24 cells in the box (2 MB of bitmap, 1 MB of counts).
  constexpr auto kMaxBitmapCells = double(1 << 24);
  double boxCells = n > 0 ? 1.0 : 0.0;
  for (int a = 0; a < 3; ++a) boxCells *= double(high[a] - low[a] + 1);
  std::vector<std::uint64_t> keys(n);
  if (n > 0 && boxCells <= kMaxBitmapCells) {
    for (int a = 0; a < 3; ++a) {
      low_[a] = low[a];
      extent_[a] = std::uint32_t(high[a] - low[a] + 1);
    }
    occupied_.assign((std::size_t(boxCells) + 63) / 64, 0);
    for (std::size_t i = 0; i < n; ++i) {
      keys[i] = bitOf(cellOf[i][0], cellOf[i][1], cellOf[i][2]);
      occupied_[keys[i] >> 6] |= std::uint64_t(1) << (keys[i] & 63);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) keys[i] = keyOf(cellOf[i][0], cellOf[i][1], cellOf[i][2]);
  }
  return keys;
}

void RadiusGrid::buildRanks(const std::vector<std::uint64_t>& keys) {
  rankBefore_.resize(occupied_.size());
  std::uint32_t cells = 0;
  for (std::size_t w = 0; w < occupied_.size(); ++w) {
    rankBefore_[w] = cells;
    cells += std::uint32_t(popCount64(occupied_[w]));
  }
  // The k-th occupied cell in bit order is the k-th group of sorted_.
  cellStart_.reserve(std::size_t(cells) + 1);
  for (std::size_t i = 0; i < order_.size(); ++i)
    if (i == 0 || keys[order_[i]] != keys[order_[i - 1]]) cellStart_.push_back(std::uint32_t(i));
  cellStart_.push_back(std::uint32_t(order_.size()));
}

void RadiusGrid::buildSlots(const std::vector<std::uint64_t>& keys) {
  const std::size_t n = order_.size();
  std::size_t cells = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || keys[order_[i]] != keys[order_[i - 1]]) ++cells;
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

std::size_t RadiusGrid::memoryBytes() const {
  return order_.capacity() * sizeof(std::uint32_t) + sorted_.capacity() * sizeof(Vec3f) +
         slots_.capacity() * sizeof(Slot) + occupied_.capacity() * sizeof(std::uint64_t) +
         rankBefore_.capacity() * sizeof(std::uint32_t) +
         cellStart_.capacity() * sizeof(std::uint32_t);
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
