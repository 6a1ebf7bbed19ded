#include "desktop/synth/PlanRaster.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>

namespace plumb {
namespace synth {
namespace {

constexpr std::uint8_t kOutside = 0, kWall = 1, kRoom = 2;
constexpr int kUnbounded = std::numeric_limits<int>::max() / 4;
/// Grid kept beyond each band so that wall cross extents near the band edge are seen whole.
constexpr int kMarginMm = 1000;

using ZRanges = std::vector<std::pair<int, int>>;

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = int(i);
  }
  int find(int a) {
    while (parent_[a] != a) {
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  /// The smaller index becomes the root, which keeps the output order independent of merges.
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent_[b] = a;
  }

 private:
  std::vector<int> parent_;
};

/// The straight wall a cell belongs to: its axis and cross extent.
struct WallKey {
  int axis = -1;  ///< 0: thin in y (runs along x); 1: thin in x; -1: corner or junction.
  int lo = 0, hi = 0;

  bool operator==(const WallKey& o) const { return axis == o.axis && lo == o.lo && hi == o.hi; }
  int thickness() const { return axis < 0 ? 0 : hi - lo; }
};

/// Interned sets of opening z ranges, one per distinct combination found on wall cells.
class ProfileTable {
 public:
  explicit ProfileTable(int wallHeightMm) : wallHeightMm_(wallHeightMm), profiles_(1) {
    index_[ZRanges{}] = 0;
  }

  int withOpening(int profile, int z0, int z1) {
    ZRanges ranges = profiles_[profile];
    ranges.emplace_back(z0, z1);
    std::sort(ranges.begin(), ranges.end());
    const auto inserted = index_.emplace(ranges, int(profiles_.size()));
    if (inserted.second) profiles_.push_back(std::move(ranges));
    return inserted.first->second;
  }

  /// Solid z intervals of a wall cell: [0, wall height] minus its openings.
  ZRanges solid(int profile) const {
    ZRanges out;
    int z = 0;
    for (const auto& opening : profiles_[profile]) {
      const int a = std::max(opening.first, 0), b = std::min(opening.second, wallHeightMm_);
      if (a > z) out.emplace_back(z, a);
      z = std::max(z, b);
    }
    if (z < wallHeightMm_) out.emplace_back(z, wallHeightMm_);
    return out;
  }

 private:
  int wallHeightMm_;
  std::vector<ZRanges> profiles_;
  std::map<ZRanges, int> index_;
};

struct BandWall {
  WallKey key;
  bool touchesOutside = false;
  bool atBottom = false, atTop = false;       ///< Continues across the band's lower/upper edge.
  std::vector<std::pair<MmRect, int>> rects;  ///< Plan rectangle and opening profile.
};

/// Cell index range [first, last) between two coordinates that are grid lines (after clamping).
std::pair<int, int> cellRange(const std::vector<int>& lines, int a, int b) {
  a = std::clamp(a, lines.front(), lines.back());
  b = std::clamp(b, lines.front(), lines.back());
  const auto first = std::lower_bound(lines.begin(), lines.end(), a) - lines.begin();
  const auto last = std::lower_bound(lines.begin(), lines.end(), b) - lines.begin();
  return {int(first), int(last)};
}

void sortUnique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Merges runs of equal cells (per row, then identical runs of consecutive rows) into
/// rectangles. `value(i, j)` is -1 for cells to skip; `emit(i0, i1, j0, j1, value)`.
template <typename Value, typename Emit>
void mergeRectangles(int nx, int rowBegin, int rowEnd, Value value, Emit emit) {
  struct Run {
    int i0, i1;
    std::int64_t value;
    int j0;
  };
  std::vector<Run> open;
  for (int j = rowBegin; j <= rowEnd; ++j) {
    std::vector<Run> current;
    if (j < rowEnd) {
      for (int i = 0; i < nx;) {
        const std::int64_t v = value(i, j);
        if (v < 0) {
          ++i;
          continue;
        }
        const int start = i;
        while (i < nx && value(i, j) == v) ++i;
        current.push_back({start, i, v, j});
      }
    }
    // Runs of a row are disjoint and ascending, so an identical run above is found in one pass.
    std::size_t k = 0;
    for (Run& run : current) {
      for (; k < open.size() && open[k].i0 < run.i0; ++k)
        emit(open[k].i0, open[k].i1, open[k].j0, j, open[k].value);
      if (k < open.size() && open[k].i0 == run.i0 && open[k].i1 == run.i1 &&
          open[k].value == run.value) {
        run.j0 = open[k].j0;
        ++k;
      }
    }
    for (; k < open.size(); ++k) emit(open[k].i0, open[k].i1, open[k].j0, j, open[k].value);
    open = std::move(current);
  }
}

class BandRaster {
 public:
  BandRaster(const RasterInput& input, ProfileTable& profiles, int domainX0, int domainX1,
             int bandY0, int bandY1)
      : input_(input), profiles_(profiles), bandY0_(bandY0), bandY1_(bandY1) {
    buildGrid(domainX0, domainX1);
    paint();
    measureExtents();
    groupCells();
  }

  std::vector<BandWall> walls;
  std::vector<MmRect> footprint;

 private:
  int cell(int i, int j) const { return j * nx_ + i; }
  bool emitted(int j) const { return j >= rowBegin_ && j < rowEnd_; }
  bool isWall(int i, int j) const {
    return i >= 0 && i < nx_ && j >= 0 && j < ny_ && label_[cell(i, j)] == kWall;
  }

  void buildGrid(int domainX0, int domainX1) {
    const int te = input_.exteriorWallMm;
    const int y0 = bandY0_ - kMarginMm, y1 = bandY1_ + kMarginMm;
    xs_ = {domainX0, domainX1};
    ys_ = {y0, y1, bandY0_, bandY1_};
    auto addX = [&](int v) { xs_.push_back(std::clamp(v, domainX0, domainX1)); };
    auto addY = [&](int v) { ys_.push_back(std::clamp(v, y0, y1)); };
    for (std::size_t r = 0; r < input_.rooms.size(); ++r) {
      const MmRect& room = input_.rooms[r];
      const MmRect e = room.expanded(te);
      if (e.y1 <= y0 || e.y0 >= y1) continue;
      rooms_.push_back(int(r));
      for (int v : {e.x0, room.x0, room.x1, e.x1}) addX(v);
      for (int v : {e.y0, room.y0, room.y1, e.y1}) addY(v);
    }
    for (std::size_t o = 0; o < input_.openings.size(); ++o) {
      const MmRect& p = input_.openings[o].plan;
      if (p.y1 <= y0 || p.y0 >= y1) continue;
      openings_.push_back(int(o));
      addX(p.x0), addX(p.x1), addY(p.y0), addY(p.y1);
    }
    sortUnique(xs_);
    sortUnique(ys_);
    nx_ = int(xs_.size()) - 1;
    ny_ = int(ys_.size()) - 1;
    rowBegin_ = cellRange(ys_, bandY0_, bandY1_).first;
    rowEnd_ = cellRange(ys_, bandY0_, bandY1_).second;
  }

  void fill(const MmRect& r, std::uint8_t value) {
    const auto [i0, i1] = cellRange(xs_, r.x0, r.x1);
    const auto [j0, j1] = cellRange(ys_, r.y0, r.y1);
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) label_[cell(i, j)] = value;
  }

  void paint() {
    label_.assign(std::size_t(nx_) * ny_, kOutside);
    profile_.assign(label_.size(), 0);
    for (int r : rooms_) fill(input_.rooms[r].expanded(input_.exteriorWallMm), kWall);
    for (int r : rooms_) fill(input_.rooms[r], kRoom);
    for (int o : openings_) {
      const PlanOpening& opening = input_.openings[o];
      const auto [i0, i1] = cellRange(xs_, opening.plan.x0, opening.plan.x1);
      const auto [j0, j1] = cellRange(ys_, opening.plan.y0, opening.plan.y1);
      for (int j = j0; j < j1; ++j)
        for (int i = i0; i < i1; ++i)
          if (label_[cell(i, j)] == kWall)
            profile_[cell(i, j)] =
                profiles_.withOpening(profile_[cell(i, j)], opening.z0Mm, opening.z1Mm);
    }
  }

  /// Cross extents: for each wall cell, the contiguous wall run through it along x and along y.
  void measureExtents() {
    const int te = input_.exteriorWallMm;
    std::vector<int> extentX(label_.size(), kUnbounded), extentY(label_.size(), kUnbounded);
    std::vector<WallKey> keyX(label_.size()), keyY(label_.size());
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_;) {
        if (!isWall(i, j)) {
          ++i;
          continue;
        }
        const int start = i;
        while (i < nx_ && isWall(i, j)) ++i;
        const bool bounded = start > 0 && i < nx_;
        for (int k = start; k < i; ++k) {
          extentX[cell(k, j)] = bounded ? xs_[i] - xs_[start] : kUnbounded;
          keyX[cell(k, j)] = {1, xs_[start], xs_[i]};
        }
      }
    }
    for (int i = 0; i < nx_; ++i) {
      for (int j = 0; j < ny_;) {
        if (!isWall(i, j)) {
          ++j;
          continue;
        }
        const int start = j;
        while (j < ny_ && isWall(i, j)) ++j;
        const bool bounded = start > 0 && j < ny_;
        for (int k = start; k < j; ++k) {
          extentY[cell(i, k)] = bounded ? ys_[j] - ys_[start] : kUnbounded;
          keyY[cell(i, k)] = {0, ys_[start], ys_[j]};
        }
      }
    }
    key_.assign(label_.size(), WallKey{});
    for (std::size_t c = 0; c < label_.size(); ++c) {
      if (label_[c] != kWall) continue;
      if (extentY[c] <= te && extentY[c] <= extentX[c]) {
        key_[c] = keyY[c];
      } else if (extentX[c] <= te) {
        key_[c] = keyX[c];
      }
    }
  }

  void groupCells() {
    DisjointSets sets(label_.size());
    std::vector<char> assigned(label_.size(), 0);
    for (int j = rowBegin_; j < rowEnd_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const int c = cell(i, j);
        if (label_[c] != kWall || key_[c].axis < 0) continue;
        assigned[c] = 1;
        if (isWall(i + 1, j) && key_[c + 1] == key_[c]) sets.unite(c, c + 1);
        if (j + 1 < rowEnd_ && isWall(i, j + 1) && key_[cell(i, j + 1)] == key_[c])
          sets.unite(c, cell(i, j + 1));
      }
    }
    // Corners and junctions join neighbouring walls, the thickest first: exterior walls grow
    // through all the junction cells they touch (a partition ending at a facade stops at the
    // facade's face) before interior walls do. A joined cell also bridges the wall to its
    // continuation on the other side.
    const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
    std::vector<int> thicknesses;
    for (int j = rowBegin_; j < rowEnd_; ++j)
      for (int i = 0; i < nx_; ++i)
        if (assigned[cell(i, j)]) thicknesses.push_back(key_[cell(i, j)].thickness());
    sortUnique(thicknesses);
    for (auto t = thicknesses.rbegin(); t != thicknesses.rend(); ++t) {
      for (bool progress = true; progress;) {
        progress = false;
        for (int j = rowBegin_; j < rowEnd_; ++j) {
          for (int i = 0; i < nx_; ++i) {
            const int c = cell(i, j);
            if (label_[c] != kWall || assigned[c]) continue;
            int from = -1;
            for (int n = 0; n < 4 && from < 0; ++n) {
              const int ni = i + di[n], nj = j + dj[n];
              if (emitted(nj) && isWall(ni, nj) && assigned[cell(ni, nj)] &&
                  key_[cell(ni, nj)].thickness() == *t)
                from = cell(ni, nj);
            }
            if (from < 0) continue;
            key_[c] = key_[from];
            for (int n = 0; n < 4; ++n) {
              const int ni = i + di[n], nj = j + dj[n];
              if (emitted(nj) && isWall(ni, nj) && assigned[cell(ni, nj)] &&
                  key_[cell(ni, nj)] == key_[c])
                sets.unite(c, cell(ni, nj));
            }
            assigned[c] = 1;
            progress = true;
          }
        }
      }
    }
    // Junction areas touching no straight wall form walls of their own.
    for (int j = rowBegin_; j < rowEnd_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const int c = cell(i, j);
        if (label_[c] != kWall || assigned[c]) continue;
        if (isWall(i + 1, j) && !assigned[c + 1]) sets.unite(c, c + 1);
        if (j + 1 < rowEnd_ && isWall(i, j + 1) && !assigned[cell(i, j + 1)])
          sets.unite(c, cell(i, j + 1));
      }
    }

    std::vector<int> group(label_.size(), -1);
    for (int j = rowBegin_; j < rowEnd_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const int c = cell(i, j);
        if (label_[c] != kWall) continue;
        const int root = sets.find(c);
        if (group[root] < 0) {
          group[root] = int(walls.size());
          walls.emplace_back();
          walls.back().key = key_[root];
        }
        const int g = group[c] = group[root];
        BandWall& wall = walls[g];
        for (int n = 0; n < 4; ++n) {
          const int ni = i + di[n], nj = j + dj[n];
          if (ni >= 0 && ni < nx_ && nj >= 0 && nj < ny_ && label_[cell(ni, nj)] == kOutside)
            wall.touchesOutside = true;
        }
        if (j == rowBegin_ && isWall(i, j - 1)) wall.atBottom = true;
        if (j == rowEnd_ - 1 && isWall(i, j + 1)) wall.atTop = true;
      }
    }

    mergeRectangles(
        nx_, rowBegin_, rowEnd_,
        [&](int i, int j) -> std::int64_t {
          const int c = cell(i, j);
          return label_[c] == kWall ? (std::int64_t(group[c]) << 32) + profile_[c] : -1;
        },
        [&](int i0, int i1, int j0, int j1, std::int64_t value) {
          walls[std::size_t(value >> 32)].rects.push_back(
              {MmRect{xs_[i0], ys_[j0], xs_[i1], ys_[j1]}, int(value & 0xffffffff)});
        });
    mergeRectangles(
        nx_, rowBegin_, rowEnd_,
        [&](int i, int j) -> std::int64_t { return label_[cell(i, j)] == kOutside ? -1 : 0; },
        [&](int i0, int i1, int j0, int j1, std::int64_t) {
          footprint.push_back({xs_[i0], ys_[j0], xs_[i1], ys_[j1]});
        });
  }

  const RasterInput& input_;
  ProfileTable& profiles_;
  int bandY0_, bandY1_;
  std::vector<int> rooms_, openings_;
  std::vector<int> xs_, ys_;
  int nx_ = 0, ny_ = 0;
  int rowBegin_ = 0, rowEnd_ = 0;
  std::vector<std::uint8_t> label_;
  std::vector<int> profile_;
  std::vector<WallKey> key_;
};

}  // namespace

RasterResult rasterizePlan(const RasterInput& input) {
  RasterResult result;
  if (input.rooms.empty()) return result;
  const int te = input.exteriorWallMm;
  MmRect bounds = input.rooms.front();
  for (const MmRect& r : input.rooms) {
    bounds.x0 = std::min(bounds.x0, r.x0), bounds.y0 = std::min(bounds.y0, r.y0);
    bounds.x1 = std::max(bounds.x1, r.x1), bounds.y1 = std::max(bounds.y1, r.y1);
  }
  bounds = bounds.expanded(te);
  std::vector<int> edges = {bounds.y0};
  for (int cut : input.tileCutsY)
    if (cut > edges.back() && cut < bounds.y1) edges.push_back(cut);
  edges.push_back(bounds.y1);

  ProfileTable profiles(input.wallHeightMm);
  std::vector<BandWall> walls;
  std::vector<std::size_t> bandStart;
  for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
    BandRaster band(input, profiles, bounds.x0 - kMarginMm, bounds.x1 + kMarginMm, edges[b],
                    edges[b + 1]);
    bandStart.push_back(walls.size());
    for (BandWall& w : band.walls) walls.push_back(std::move(w));
    result.footprint.insert(result.footprint.end(), band.footprint.begin(), band.footprint.end());
  }
  bandStart.push_back(walls.size());

  // A straight wall crossing a band edge continues with the same key on the other side.
  DisjointSets sets(walls.size());
  for (std::size_t b = 1; b + 1 < bandStart.size(); ++b) {
    for (std::size_t upper = bandStart[b]; upper < bandStart[b + 1]; ++upper) {
      if (!walls[upper].atBottom || walls[upper].key.axis < 0) continue;
      for (std::size_t lower = bandStart[b - 1]; lower < bandStart[b]; ++lower)
        if (walls[lower].atTop && walls[lower].key == walls[upper].key)
          sets.unite(int(lower), int(upper));
    }
  }

  std::vector<int> output(walls.size(), -1);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const int root = sets.find(int(k));
    if (output[root] < 0) {
      output[root] = int(result.walls.size());
      result.walls.emplace_back();
    }
    RasterWall& out = result.walls[output[root]];
    const BandWall& in = walls[k];
    out.thicknessMm = std::max(out.thicknessMm, in.key.thickness());
    out.exterior =
        out.thicknessMm > 0 ? 3 * out.thicknessMm > 2 * te : (out.exterior || in.touchesOutside);
    for (const auto& [rect, profile] : in.rects)
      for (const auto& [z0, z1] : profiles.solid(profile))
        out.boxes.push_back(MmBox::fromPlan(rect, z0, z1));
  }
  return result;
}

}  // namespace synth
}  // namespace plumb
