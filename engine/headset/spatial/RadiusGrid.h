#pragma once
// Fixed-radius neighbour search over a static point set, on a uniform grid.
//
// Points are bucketed into cubic cells of `cellSizeM`; a query visits the cells that the query
// ball touches. When the points' bounding box has few enough cells, a bitmap of the occupied
// ones over it finds a cell's points by rank (the occupied cells before it, from a count per
// 64 cells and a popcount): 4 bytes per occupied cell and 1.5 bits per cell of the box, and
// empty cells, most of what a miss visits, are answered by one bit. Otherwise an open-addressing
// hash table of the occupied cells does (16 bytes per slot, at most half full). For the
// fixed-radius queries of normals and FPFH on surface clouds (radius close to the cell size), this
// is faster than a k-d tree and keeps every bucket contiguous in memory. A registration model
// holds two grids per workspace, so their bytes count on a headset.

#include <cmath>
#include <cstdint>
#include <vector>

#include "headset/common/WorkCount.h"
#include "headset/geometry/PointCloud.h"

namespace plumb {

/// The set bits of `word`: the CPU's instruction where the target has one (ARM64; x86-64 with
/// POPCNT), otherwise by halves in registers (the compiler's generic one is a call to a table).
inline int popCount64(std::uint64_t word) {
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__aarch64__) || defined(__POPCNT__))
  return __builtin_popcountll(word);
#else
  word = word - ((word >> 1) & 0x5555555555555555ull);
  word = (word & 0x3333333333333333ull) + ((word >> 2) & 0x3333333333333333ull);
  word = (word + (word >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return int((word * 0x0101010101010101ull) >> 56);
#endif
}

struct Neighbor {
  std::uint32_t index;
  float squaredDistance;
};

class RadiusGrid {
 public:
  /// `points` must outlive the grid. `cellSizeM` > 0; the best choice is the usual query radius.
  RadiusGrid(const std::vector<Vec3f>& points, float cellSizeM);

  /// Calls `visit(index, squaredDistance)` for every point within `radiusM` of `query`
  /// (the query point itself included when it is in the set). The order is unspecified.
  template <class Visit>
  void forEachWithin(const Vec3f& query, float radiusM, Visit&& visit) const;

  /// True when some point lies within `radiusM` of `query`; stops at the first one found,
  /// looking in the query's own cell first.
  bool anyWithin(const Vec3f& query, float radiusM) const;

  /// The points within `radiusM`, nearest first. With `maxCount` > 0 only the nearest `maxCount`.
  void search(const Vec3f& query, float radiusM, std::size_t maxCount,
              std::vector<Neighbor>& out) const;

  float cellSize() const { return cellSize_; }
  /// Heap bytes the grid holds (not the points it was built on).
  std::size_t memoryBytes() const;
  /// True when cells are found by rank in the bitmap, false when by hash.
  bool ranked() const { return !occupied_.empty(); }
  const std::vector<Vec3f>& points() const { return points_; }

 private:
  struct Slot {
    std::uint64_t key = kEmpty;
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
  };
  /// A cell's points: sorted_[begin, end).
  struct Range {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);

  std::uint64_t keyOf(int ix, int iy, int iz) const;
  /// The cells' keys (bits of the box when ranked, hash keys otherwise), with the box set.
  std::vector<std::uint64_t> cellKeys(const std::vector<Vec3f>& points);
  void buildRanks(const std::vector<std::uint64_t>& keys);
  void buildSlots(const std::vector<std::uint64_t>& keys);
  const Slot* find(std::uint64_t key) const;
  /// The cell's points (an empty range when it has none).
  Range cell(int ix, int iy, int iz) const;
  /// The cell's bit in the bitmap, or kOutside when the cell lies outside its box.
  std::size_t bitOf(int ix, int iy, int iz) const;
  static constexpr std::size_t kOutside = ~std::size_t(0);

  const std::vector<Vec3f>& points_;
  float cellSize_;
  float inverseCell_;
  std::vector<std::uint32_t> order_;  ///< Point indices grouped by cell.
  std::vector<Vec3f> sorted_;         ///< points_[order_[i]], for locality.
  std::vector<Slot> slots_;           ///< Not ranked: open addressing, a power of two.
  std::uint64_t mask_ = 0;
  int low_[3] = {0, 0, 0};                 ///< First cell of the bitmap's box.
  std::uint32_t extent_[3] = {0, 0, 0};    ///< Cells along each axis of the box.
  std::vector<std::uint64_t> occupied_;    ///< Ranked: one bit per cell of the box.
  std::vector<std::uint32_t> rankBefore_;  ///< Ranked: occupied cells before each word.
  std::vector<std::uint32_t> cellStart_;   ///< Ranked: the k-th occupied cell's first point.
};

inline std::size_t RadiusGrid::bitOf(int ix, int iy, int iz) const {
  const auto x = std::uint32_t(ix - low_[0]);
  const auto y = std::uint32_t(iy - low_[1]);
  const auto z = std::uint32_t(iz - low_[2]);
  if (x >= extent_[0] || y >= extent_[1] || z >= extent_[2]) return kOutside;
  return (std::size_t(z) * extent_[1] + y) * extent_[0] + x;
}

inline RadiusGrid::Range RadiusGrid::cell(int ix, int iy, int iz) const {
  if (!occupied_.empty()) {
    const std::size_t bit = bitOf(ix, iy, iz);
    if (bit == kOutside) return {};
    const std::uint64_t word = occupied_[bit >> 6];
    const std::uint64_t below = (std::uint64_t(1) << (bit & 63)) - 1;
    if (!(word >> (bit & 63) & 1)) return {};
    const std::size_t k = rankBefore_[bit >> 6] + std::size_t(popCount64(word & below));
    return {cellStart_[k], cellStart_[k + 1]};
  }
  const Slot* slot = find(keyOf(ix, iy, iz));
  return slot == nullptr ? Range{} : Range{slot->begin, slot->end};
}

inline std::uint64_t RadiusGrid::keyOf(int ix, int iy, int iz) const {
  constexpr std::int64_t kBias = 1 << 20;
  return (std::uint64_t(ix + kBias) << 42) | (std::uint64_t(iy + kBias) << 21) |
         std::uint64_t(iz + kBias);
}

inline const RadiusGrid::Slot* RadiusGrid::find(std::uint64_t key) const {
  std::uint64_t h = (key * 0x9E3779B97F4A7C15ull) >> 20;
  for (;;) {
    const Slot& slot = slots_[h & mask_];
    if (slot.key == key) return &slot;
    if (slot.key == kEmpty) return nullptr;
    ++h;
  }
}

template <class Visit>
void RadiusGrid::forEachWithin(const Vec3f& query, float radiusM, Visit&& visit) const {
  countWork(Work::NeighbourQueries, 1);
  const float r2 = radiusM * radiusM;
  const Vec3f lo = (query.array() - radiusM) * inverseCell_;
  const Vec3f hi = (query.array() + radiusM) * inverseCell_;
  const int x0 = int(std::floor(lo.x())), x1 = int(std::floor(hi.x()));
  const int y0 = int(std::floor(lo.y())), y1 = int(std::floor(hi.y()));
  const int z0 = int(std::floor(lo.z())), z1 = int(std::floor(hi.z()));
  for (int ix = x0; ix <= x1; ++ix) {
    for (int iy = y0; iy <= y1; ++iy) {
      for (int iz = z0; iz <= z1; ++iz) {
        const Range range = cell(ix, iy, iz);
        for (std::uint32_t i = range.begin; i < range.end; ++i) {
          const float d2 = (sorted_[i] - query).squaredNorm();
          if (d2 <= r2) visit(order_[i], d2);
        }
      }
    }
  }
}

inline bool RadiusGrid::anyWithin(const Vec3f& query, float radiusM) const {
  countWork(Work::NeighbourQueries, 1);
  const float r2 = radiusM * radiusM;
  const auto cellHas = [&](int ix, int iy, int iz) {
    const Range range = cell(ix, iy, iz);
    for (std::uint32_t i = range.begin; i < range.end; ++i)
      if ((sorted_[i] - query).squaredNorm() <= r2) return true;
    return false;
  };
  const Vec3f c = query * inverseCell_;
  const int cx = int(std::floor(c.x())), cy = int(std::floor(c.y())), cz = int(std::floor(c.z()));
  if (cellHas(cx, cy, cz)) return true;
  const Vec3f lo = (query.array() - radiusM) * inverseCell_;
  const Vec3f hi = (query.array() + radiusM) * inverseCell_;
  for (int ix = int(std::floor(lo.x())); ix <= int(std::floor(hi.x())); ++ix)
    for (int iy = int(std::floor(lo.y())); iy <= int(std::floor(hi.y())); ++iy)
      for (int iz = int(std::floor(lo.z())); iz <= int(std::floor(hi.z())); ++iz)
        if ((ix != cx || iy != cy || iz != cz) && cellHas(ix, iy, iz)) return true;
  return false;
}

}  // namespace plumb
