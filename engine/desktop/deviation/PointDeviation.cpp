#include "desktop/deviation/PointDeviation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <utility>

#include "desktop/raycast/TriangleDistance.h"

namespace plumb {
namespace {

/// Points are searched cell by cell: one candidate list per cell of this size serves all its
/// points. Measured on 1 M points near the sample apartment's surfaces: 0.35 m cells take
/// 80 % longer to list than 0.6 m ones and search no faster; 0.75 m gains nothing more.
constexpr float kCellM = 0.6f;
/// The candidate lists are complete for answers up to this far; most points lie much closer.
constexpr float kReachM = 0.15f;
/// Rounding allowance of the float bounds (coordinates of a site within a few hundred metres).
constexpr float kFloatMarginM = 1e-4f;
/// How many points ahead the search asks for their answers' slots.
constexpr std::uint32_t kPrefetchAhead = 8;
/// Beyond this many cells in the points' bounding box the search goes point by point.
constexpr double kMaxCells = 64e6;

/// Asks the kernel to back [data, data + bytes) with huge pages before it is first touched:
/// the search's buffers are tens of megabytes, and faulting them in 4 KiB page by page costs
/// more than the search itself on some virtual machines.
void adviseHugePages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (at + kHuge - 1) & ~(kHuge - 1), end = (at + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

/// The allocator of the search's own buffers: whole huge pages, and elements left
/// uninitialised (the parallel loop that fills a buffer is the first to touch it).
template <class T>
struct ScratchAllocator {
  using value_type = T;
  static constexpr std::size_t kAlign = std::size_t(2) << 20;
  ScratchAllocator() = default;
  template <class U>
  ScratchAllocator(const ScratchAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = (n * sizeof(T) + kAlign - 1) / kAlign * kAlign;
    void* data = std::aligned_alloc(kAlign, bytes);
    if (!data) throw std::bad_alloc();
    adviseHugePages(data, bytes);
    return static_cast<T*>(data);
  }
  void deallocate(T* data, std::size_t) noexcept { std::free(data); }
  template <class U>
  void construct(U* at) noexcept {
    ::new (static_cast<void*>(at)) U;
  }
  template <class U, class... Args>
  void construct(U* at, Args&&... args) {
    ::new (static_cast<void*>(at)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const ScratchAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const ScratchAllocator<U>&) const noexcept {
    return false;
  }
};
template <class T>
using ScratchVector = std::vector<T, ScratchAllocator<T>>;

/// The result's storage, with huge pages where it has whole ones.
template <class T>
std::vector<T> resultVector(std::size_t n) {
  std::vector<T> v;
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  v.resize(n);
  return v;
}

double quantileOfSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double at = q * double(sorted.size() - 1);
  const std::size_t lo = std::size_t(at);
  const std::size_t hi = std::min(sorted.size() - 1, lo + 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - double(lo));
}

/// A triangle's plane and the three planes through its edges, perpendicular to it (the
/// triangle lies on the first and inside the others): the distance to the half-plane beyond
/// the edge a point lies farthest outside of bounds its distance to the triangle from below.
struct TriangleBounds {
  Vec3d normal;
  double offset;
  std::array<Vec3d, 3> edgeNormal;
  std::array<double, 3> edgeOffset;

  TriangleBounds(const Vec3f& af, const Vec3f& bf, const Vec3f& cf) {
    const std::array<Vec3d, 3> v = {af.cast<double>(), bf.cast<double>(), cf.cast<double>()};
    normal = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
    offset = normal.dot(v[0]);
    for (std::size_t e = 0; e < 3; ++e) {
      const Vec3d edge = v[(e + 1) % 3] - v[e];
      Vec3d m = edge.cross(normal);  // points away from the triangle for CCW corners
      const double length = m.norm();
      if (length > 0) m /= length;
      if (m.dot(v[(e + 2) % 3] - v[e]) > 0) m = -m;
      edgeNormal[e] = m;
      edgeOffset[e] = m.dot(v[e]) + 1e-9;
    }
  }
  /// Signed height of `q` over the plane, and how far it lies outside the farthest edge
  /// (negative inside the triangle).
  double above(const Vec3d& q) const { return normal.dot(q) - offset; }
  double outside(const Vec3d& q) const {
    double out = -1;
    for (std::size_t e = 0; e < 3; ++e) out = std::max(out, edgeNormal[e].dot(q) - edgeOffset[e]);
    return out;
  }
  /// How far `q` must at least be from the triangle.
  double below(const Vec3d& q) const {
    const double a = above(q), o = std::max(0.0, outside(q));
    return std::sqrt(a * a + o * o);
  }
};

/// The same bounds in float, one cache line per triangle: plane normal and offset, then each
/// edge plane's normal and offset.
using QuickBounds = std::array<float, 16>;

QuickBounds quickBounds(const TriangleBounds& b) {
  QuickBounds q{};
  for (int k = 0; k < 3; ++k) q[std::size_t(k)] = float(b.normal[k]);
  q[3] = float(b.offset);
  for (std::size_t e = 0; e < 3; ++e) {
    for (int k = 0; k < 3; ++k) q[4 + 4 * e + std::size_t(k)] = float(b.edgeNormal[e][k]);
    q[7 + 4 * e] = float(b.edgeOffset[e]);
  }
  return q;
}

/// The squared lower bound of the distance from `q` to the triangle of `b`.
inline float quickBelowSquared(const QuickBounds& b, const Vec3f& q) {
  const auto plane = [&](std::size_t at) {
    return b[at] * q.x() + b[at + 1] * q.y() + b[at + 2] * q.z() - b[at + 3];
  };
  const float above = plane(0);
  const float outside = std::max(std::max(0.0f, plane(4)), std::max(plane(8), plane(12)));
  return above * above + outside * outside;
}

/// For `n` triangles whose quick bounds are laid out component by component in `soa` (16
/// rows of n), the squared lower bound of the distance from `q` to each: a loop without
/// branches, which the compiler vectorises.
void lowerBounds(const float* __restrict soa, std::uint32_t n, const Vec3f& q,
                 float* __restrict out) {
  const float x = q.x(), y = q.y(), z = q.z();
  const float* __restrict row[16];
  for (std::size_t c = 0; c < 16; ++c) row[c] = soa + c * n;
  for (std::uint32_t j = 0; j < n; ++j) {
    const float above = row[0][j] * x + row[1][j] * y + row[2][j] * z - row[3][j];
    const float e0 = row[4][j] * x + row[5][j] * y + row[6][j] * z - row[7][j];
    const float e1 = row[8][j] * x + row[9][j] * y + row[10][j] * z - row[11][j];
    const float e2 = row[12][j] * x + row[13][j] * y + row[14][j] * z - row[15][j];
    const float outside = std::max(std::max(0.0f, e0), std::max(e1, e2));
    out[j] = above * above + outside * outside;
  }
}

/// A dense grid of kCellM cells over the points' bounding box.
struct CellGrid {
  Vec3f lo, hi;
  Eigen::Vector3i dims;
  std::size_t count() const {
    return std::size_t(dims.x()) * std::size_t(dims.y()) * std::size_t(dims.z());
  }
  int coordinate(float v, int axis) const {
    return std::clamp(int((v - lo[axis]) / kCellM), 0, dims[axis] - 1);
  }
  std::size_t index(int x, int y, int z) const {
    return (std::size_t(z) * std::size_t(dims.y()) + std::size_t(y)) * std::size_t(dims.x()) +
           std::size_t(x);
  }
  std::size_t cellOf(const Vec3f& p) const {
    return index(coordinate(p.x(), 0), coordinate(p.y(), 1), coordinate(p.z(), 2));
  }
  Vec3f centre(int x, int y, int z) const {
    return lo + (Vec3f(float(x), float(y), float(z)) + Vec3f::Constant(0.5f)) * kCellM;
  }
};

CellGrid gridAround(const std::vector<Vec3f>& points) {
  using Box = std::pair<Vec3f, Vec3f>;
  const Box box = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, points.size(), 65536), Box{points[0], points[0]},
      [&](const auto& r, Box b) {
        for (std::size_t i = r.begin(); i != r.end(); ++i)
          b = {b.first.cwiseMin(points[i]), b.second.cwiseMax(points[i])};
        return b;
      },
      [](const Box& a, const Box& b) {
        return Box{a.first.cwiseMin(b.first), a.second.cwiseMax(b.second)};
      });
  CellGrid grid;
  grid.lo = box.first;
  grid.hi = box.second;
  const Eigen::Vector3d extent = ((grid.hi - grid.lo) / kCellM).cast<double>();
  if (((extent.array() + 1.0).prod()) > kMaxCells) {
    grid.dims = Eigen::Vector3i::Zero();  // too spread out for a dense table
    return grid;
  }
  grid.dims = ((grid.hi - grid.lo) / kCellM).cast<int>() + Eigen::Vector3i::Ones();
  return grid;
}

/// Contiguous ranges of `members` per cell: members[start[c], start[c + 1]) belong to cell c.
struct CellLists {
  std::vector<std::uint32_t> start;
  ScratchVector<std::uint32_t> members;
  std::uint32_t size(std::size_t c) const { return start[c + 1] - start[c]; }
  const std::uint32_t* begin(std::size_t c) const { return members.data() + start[c]; }
};

/// The points sorted into cells (a counting sort over the dense cell table).
CellLists pointsByCell(const CellGrid& grid, const std::vector<Vec3f>& points) {
  ScratchVector<std::uint32_t> cellOfPoint(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16384), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i)
      cellOfPoint[i] = std::uint32_t(grid.cellOf(points[i]));
  });
  CellLists lists;
  lists.start.assign(grid.count() + 1, 0);
  for (std::uint32_t c : cellOfPoint) ++lists.start[c + 1];
  for (std::size_t c = 0; c + 1 < lists.start.size(); ++c) lists.start[c + 1] += lists.start[c];
  lists.members.resize(points.size());
  std::vector<std::uint32_t> next(lists.start.begin(), lists.start.end() - 1);
  for (std::uint32_t i = 0; i < points.size(); ++i) lists.members[next[cellOfPoint[i]]++] = i;
  return lists;
}

/// Every triangle listed in the occupied cells it can be the nearest for within `reach`: its
/// bounding box grown by the reach, and near its plane and inside its edges' half-planes. Each
/// cell's list is in triangle order.
CellLists candidatesByCell(const TriangleMesh& mesh, const std::vector<QuickBounds>& bounds,
                           const CellGrid& grid, const CellLists& pointCells, float reach) {
  const float halfDiagonal = 0.5f * kCellM * std::sqrt(3.0f);
  const float grown = reach + 2 * kTieM;
  const float farthest = grown + halfDiagonal + kFloatMarginM;
  const auto forEachCell = [&](std::size_t t, const auto& visit) {
    const Triangle& tri = mesh.triangles[t];
    const Vec3f& a = mesh.vertices[tri[0]];
    const Vec3f& b = mesh.vertices[tri[1]];
    const Vec3f& c = mesh.vertices[tri[2]];
    const Vec3f boxLo = a.cwiseMin(b).cwiseMin(c) - Vec3f::Constant(grown);
    const Vec3f boxHi = a.cwiseMax(b).cwiseMax(c) + Vec3f::Constant(grown);
    if ((boxHi.array() < grid.lo.array()).any() || (boxLo.array() > grid.hi.array()).any()) return;
    for (int z = grid.coordinate(boxLo.z(), 2); z <= grid.coordinate(boxHi.z(), 2); ++z)
      for (int y = grid.coordinate(boxLo.y(), 1); y <= grid.coordinate(boxHi.y(), 1); ++y)
        for (int x = grid.coordinate(boxLo.x(), 0); x <= grid.coordinate(boxHi.x(), 0); ++x) {
          const std::size_t cell = grid.index(x, y, z);
          if (pointCells.size(cell) == 0) continue;
          if (quickBelowSquared(bounds[t], grid.centre(x, y, z)) > farthest * farthest) continue;
          visit(cell);
        }
  };
  // Counted first, then placed: no list of pairs to grow.
  const std::size_t cells = grid.count();
  const std::unique_ptr<std::atomic<std::uint32_t>[]> fill(new std::atomic<std::uint32_t>[cells]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 65536), [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c) fill[c].store(0, std::memory_order_relaxed);
  });
  const auto everyTriangle = [&](const auto& visit) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 64),
                      [&](const auto& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t)
                          forEachCell(t, [&](std::size_t cell) { visit(cell, t); });
                      });
  };
  everyTriangle(
      [&](std::size_t cell, std::size_t) { fill[cell].fetch_add(1, std::memory_order_relaxed); });
  CellLists lists;
  lists.start.resize(cells + 1);
  lists.start[0] = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    lists.start[c + 1] = lists.start[c] + fill[c].load(std::memory_order_relaxed);
    fill[c].store(lists.start[c], std::memory_order_relaxed);
  }
  lists.members.resize(lists.start.back());
  everyTriangle([&](std::size_t cell, std::size_t t) {
    lists.members[fill[cell].fetch_add(1, std::memory_order_relaxed)] = std::uint32_t(t);
  });
  // Placed in whatever order the threads came; put in triangle order, for the same answers
  // at any thread count.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 4096), [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c)
      if (lists.size(c) > 1)
        std::sort(lists.members.begin() + lists.start[c],
                  lists.members.begin() + lists.start[c + 1]);
  });
  return lists;
}

/// The nearest point of the scene to every point within `maxDistanceM`, cell by cell:
/// `answer(i, point, nearest)` for every point found within the reach (kReachM); the points
/// that may have an answer beyond it, and all points when the capture is too spread out for a
/// dense cell table, are left to `beyondReach(i)`. The answers come in cell order, which is no
/// order in memory: `prefetch(i)` is called a few points ahead of point i's answer.
template <class Prefetch, class Answer, class BeyondReach>
void searchNearest(const RayScene& scene, const std::vector<Vec3f>& points, float maxDistanceM,
                   const Progress& progress, const Prefetch& prefetch, const Answer& answer,
                   const BeyondReach& beyondReach) {
  if (points.empty()) return;
  const TriangleMesh& mesh = scene.mesh();
  const float reach = std::min(maxDistanceM, kReachM);
  const CellGrid grid = gridAround(points);
  if (grid.dims.isZero()) {
    // A capture so spread out that a dense cell table would not fit: point by point.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 4096), [&](const auto& r) {
      if (progress.cancelled()) return;
      for (std::size_t i = r.begin(); i != r.end(); ++i) beyondReach(i);
    });
    return;
  }
  const CellLists pointCells = pointsByCell(grid, points);
  std::vector<TriangleBounds> bounds;
  bounds.reserve(mesh.triangles.size());
  for (const Triangle& tri : mesh.triangles)
    bounds.emplace_back(mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
  std::vector<QuickBounds> quick(bounds.size());
  for (std::size_t t = 0; t < bounds.size(); ++t) quick[t] = quickBounds(bounds[t]);
  const CellLists candidates = candidatesByCell(mesh, quick, grid, pointCells, reach);
  // The points gathered in cell order in one pass, which keeps many reads in flight (read one
  // by one in the search, each would stall it).
  ScratchVector<Vec3f> sorted(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16384), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) sorted[k] = points[pointCells.members[k]];
  });
  std::vector<std::uint32_t> cells;
  for (std::size_t c = 0; c + 1 < pointCells.start.size(); ++c)
    if (pointCells.size(c) > 0) cells.push_back(std::uint32_t(c));

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.size(), 64), [&](const auto& r) {
    if (progress.cancelled()) return;
    std::vector<float> soa, below;
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const std::uint32_t cell = cells[k];
      const std::uint32_t* list = candidates.begin(cell);
      const std::uint32_t listSize = candidates.size(cell);
      soa.resize(16 * std::size_t(listSize));
      below.resize(listSize);
      for (std::uint32_t j = 0; j < listSize; ++j)
        for (std::size_t c = 0; c < 16; ++c) soa[c * listSize + j] = quick[list[j]][c];
      for (std::uint32_t at = pointCells.start[cell]; at < pointCells.start[cell + 1]; ++at) {
        if (at + kPrefetchAhead < pointCells.members.size())
          prefetch(pointCells.members[at + kPrefetchAhead]);
        const std::uint32_t i = pointCells.members[at];
        const Vec3f& q = sorted[at];
        if (listSize == 0) {
          if (maxDistanceM > reach) beyondReach(i);
          continue;
        }
        const Vec3d qd = q.cast<double>();
        lowerBounds(soa.data(), listSize, q, below.data());
        // The candidate with the least bound first: over a triangle's inside the bound is the
        // distance, so the rest mostly fall away at a glance.
        std::uint32_t first = 0;
        float least = below[0];
        for (std::uint32_t j = 1; j < listSize; ++j) {  // without branches: no mispredictions
          const bool less = below[j] < least;
          least = less ? below[j] : least;
          first = less ? j : first;
        }
        ClosestPoint best;
        int bestSide = 0;
        std::array<std::pair<float, int>, 16> near;  // only the first nearCount are read
        std::size_t nearCount = 0;
        const auto test = [&](std::uint32_t j) {
          const std::uint32_t t = list[j];
          const TriangleBounds& b = bounds[t];
          const double above = b.above(qd);
          const double outside = b.outside(qd);
          const Triangle& tri = mesh.triangles[t];
          const Vec3f& va = mesh.vertices[tri[0]];
          const Vec3f& vb = mesh.vertices[tri[1]];
          const Vec3f& vc = mesh.vertices[tri[2]];
          // Over the triangle's inside the nearest point is the foot of the perpendicular;
          // elsewhere it lies on an edge or a corner.
          const Vec3f p = outside <= 0 ? Vec3f((qd - above * b.normal).cast<float>())
                                       : closestPointOnTriangle(q, va, vb, vc);
          const float d = outside <= 0 ? float(std::fabs(above)) : (p - q).norm();
          if (d > best.distance + kTieM) return;
          const float along = (vb - va).cross(vc - va).dot(q - p);
          const double height = outside <= 0 ? above : double(along);
          const int side = height > 0 ? 1 : height < 0 ? -1 : 0;
          near[nearCount++ % near.size()] = {d, side};
          if (d < best.distance) {
            best.point = p;
            best.distance = d;
            best.triangle = t;
            bestSide = side;
          }
        };
        test(first);
        for (std::uint32_t j = 0; j < listSize; ++j) {
          // A first look in float, with a margin for its rounding.
          const float limit = best.distance + kTieM + kFloatMarginM;
          if (j != first && below[j] <= limit * limit) test(j);
        }
        if (!(best.distance <= reach)) {
          if (maxDistanceM > reach) beyondReach(i);  // the answer, if any, lies beyond the reach
          continue;
        }
        if (!(best.distance < maxDistanceM)) continue;
        for (std::size_t n = 0; n < std::min(nearCount, near.size()); ++n)
          if (near[n].first <= best.distance + kTieM && near[n].second != 0 &&
              near[n].second != bestSide)
            best.opposedTie = true;
        answer(i, q, best);
      }
    }
  });
}

/// Embree's answer for a point the cell lists cannot answer: within the reach first (most
/// are), then within the whole limit.
ClosestPoint closestBeyondReach(const RayScene& scene, const Vec3f& point, float maxDistanceM) {
  ClosestPoint c = scene.closest(point, std::min(maxDistanceM, kReachM));
  if (!c.found() && maxDistanceM > kReachM) c = scene.closest(point, maxDistanceM);
  return c;
}

}  // namespace

std::vector<ClosestPoint> closestTriangles(const RayScene& scene, const std::vector<Vec3f>& points,
                                           float maxDistanceM, const Progress& progress) {
  std::vector<ClosestPoint> out = resultVector<ClosestPoint>(points.size());
  searchNearest(
      scene, points, maxDistanceM, progress, [&](std::size_t i) { __builtin_prefetch(&out[i], 1); },
      [&](std::size_t i, const Vec3f&, const ClosestPoint& nearest) { out[i] = nearest; },
      [&](std::size_t i) { out[i] = closestBeyondReach(scene, points[i], maxDistanceM); });
  return out;
}

std::vector<PointDeviation> pointDeviations(const RayScene& scene,
                                            const std::vector<std::uint32_t>& triangleElement,
                                            const std::vector<Vec3f>& points,
                                            const DeviationOptions& options,
                                            const Progress& progress) {
  progress.update("measuring deviations", 0.0);
  std::vector<PointDeviation> out = resultVector<PointDeviation>(points.size());
  const auto deviation = [&](std::size_t i, const Vec3f& point, const ClosestPoint& c) {
    PointDeviation& d = out[i];
    d.triangle = c.triangle;
    d.element = c.triangle < triangleElement.size() ? triangleElement[c.triangle] : kNoElement;
    const Vec3f offset = point - c.point;
    const float along = offset.dot(scene.unitNormal(c.triangle));
    d.signedM = along < 0 ? -c.distance : c.distance;
    d.signDefined = !c.opposedTie &&
                    (c.distance < 1e-6f || std::fabs(along) >= options.signedCos * offset.norm());
  };
  const auto prefetch = [&](std::size_t i) { __builtin_prefetch(&out[i], 1); };
  searchNearest(scene, points, options.maxDistanceM, progress, prefetch, deviation,
                [&](std::size_t i) {
                  const ClosestPoint c = closestBeyondReach(scene, points[i], options.maxDistanceM);
                  if (c.found()) deviation(i, points[i], c);
                });
  return out;
}

std::vector<ElementDeviation> elementDeviations(const std::vector<PointDeviation>& deviations,
                                                std::size_t elementCount) {
  std::vector<std::vector<double>> absolute(elementCount);
  std::vector<double> signedSum(elementCount, 0.0);
  for (const PointDeviation& d : deviations) {
    if (d.element >= elementCount) continue;
    absolute[d.element].push_back(std::fabs(double(d.signedM)));
    signedSum[d.element] += d.signedM;
  }
  std::vector<ElementDeviation> out(elementCount);
  for (std::size_t e = 0; e < elementCount; ++e) {
    std::vector<double>& a = absolute[e];
    if (a.empty()) continue;
    std::sort(a.begin(), a.end());
    ElementDeviation& s = out[e];
    s.points = a.size();
    double sum = 0;
    for (double v : a) sum += v;
    s.meanAbsM = sum / double(a.size());
    s.medianAbsM = quantileOfSorted(a, 0.5);
    s.p95AbsM = quantileOfSorted(a, 0.95);
    s.maxAbsM = a.back();
    s.biasM = signedSum[e] / double(a.size());
  }
  return out;
}

}  // namespace plumb
