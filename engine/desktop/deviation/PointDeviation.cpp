#include "desktop/deviation/PointDeviation.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>

#include "desktop/raycast/TriangleDistance.h"

namespace plumb {
namespace {

/// Points are searched cell by cell: one candidate list per cell of this size serves all its
/// points (a scan's points come in dense patches).
constexpr float kCellM = 0.35f;
/// The candidate lists are complete for answers up to this far; most points lie much closer.
constexpr float kReachM = 0.15f;
/// Rounding allowance of the float bounds (coordinates of a site within a few hundred metres).
constexpr float kFloatMarginM = 1e-4f;
/// Beyond this many cells in the points' bounding box the search goes point by point.
constexpr double kMaxCells = 64e6;

double quantileOfSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double at = q * double(sorted.size() - 1);
  const std::size_t lo = std::size_t(at);
  const std::size_t hi = std::min(sorted.size() - 1, lo + 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - double(lo));
}

/// For `n` triangles whose float bounds are laid out component by component in `soa` (16
/// rows of n: plane normal and offset, then each edge plane's normal and offset), the squared
/// distance from `q` to the half-plane beyond the edge it lies farthest outside of: the
/// triangle lies on its plane and inside its edges' planes, so it is at least that far.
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

}  // namespace

std::vector<ClosestPoint> closestTriangles(const RayScene& scene, const std::vector<Vec3f>& points,
                                           float maxDistanceM, const Progress& progress) {
  std::vector<ClosestPoint> out(points.size());
  if (points.empty()) return out;
  const TriangleMesh& mesh = scene.mesh();
  // Within `reach` of a point, its cell's candidate list holds every triangle; farther answers
  // come from the Embree query.
  const float reach = std::min(maxDistanceM, kReachM);
  const auto byEmbree = [&](std::size_t i) {
    out[i] = scene.closest(points[i], std::min(maxDistanceM, kReachM));
    if (!out[i].found() && maxDistanceM > kReachM) out[i] = scene.closest(points[i], maxDistanceM);
  };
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
  const Vec3f lo = box.first, hi = box.second;
  const Eigen::Vector3i dims = ((hi - lo) / kCellM).cast<int>() + Eigen::Vector3i::Ones();
  const double cellCount = double(dims.x()) * double(dims.y()) * double(dims.z());
  if (cellCount > kMaxCells) {
    // A capture so spread out that a dense cell table would not fit: point by point.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 4096), [&](const auto& r) {
      if (progress.cancelled()) return;
      for (std::size_t i = r.begin(); i != r.end(); ++i) byEmbree(i);
    });
    return out;
  }
  const auto cellIndex = [&](int x, int y, int z) {
    return (std::size_t(z) * std::size_t(dims.y()) + std::size_t(y)) * std::size_t(dims.x()) +
           std::size_t(x);
  };
  const auto cellCoordinate = [&](float v, int axis) {
    return std::clamp(int((v - lo[axis]) / kCellM), 0, dims[axis] - 1);
  };
  // The points sorted into cells (a counting sort over the dense cell table).
  std::vector<std::uint32_t> cellOfPoint(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16384), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3f& p = points[i];
      cellOfPoint[i] = std::uint32_t(
          cellIndex(cellCoordinate(p.x(), 0), cellCoordinate(p.y(), 1), cellCoordinate(p.z(), 2)));
    }
  });
  std::vector<std::uint32_t> pointStart(std::size_t(cellCount) + 1, 0);
  for (std::uint32_t c : cellOfPoint) ++pointStart[c + 1];
  for (std::size_t c = 0; c + 1 < pointStart.size(); ++c) pointStart[c + 1] += pointStart[c];
  std::vector<std::uint32_t> order(points.size());
  {
    std::vector<std::uint32_t> next(pointStart.begin(), pointStart.end() - 1);
    for (std::uint32_t i = 0; i < points.size(); ++i) order[next[cellOfPoint[i]]++] = i;
  }
  const auto occupied = [&](std::size_t c) { return pointStart[c + 1] > pointStart[c]; };
  // Per triangle its plane and the three planes through its edges, perpendicular to it (the
  // triangle lies on the first and inside the others): the distance to any of them bounds the
  // distance to the triangle from below.
  struct Bounds {
    Vec3d normal;
    double offset;
    std::array<Vec3d, 3> edgeNormal;
    std::array<double, 3> edgeOffset;
    /// How far `q` must at least be from the triangle.
    /// The distance to the half-plane (on the triangle's plane) beyond the edge `q` lies
    /// farthest outside of: the triangle lies inside it.
    double below(const Vec3d& q) const {
      const double above = normal.dot(q) - offset;
      double outside = 0;
      for (int e = 0; e < 3; ++e)
        outside = std::max(outside, edgeNormal[std::size_t(e)].dot(q) - edgeOffset[std::size_t(e)]);
      return std::sqrt(above * above + outside * outside);
    }
  };
  std::vector<Bounds> planes(mesh.triangles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, planes.size(), 1024), [&](const auto& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      const Triangle& tri = mesh.triangles[t];
      const std::array<Vec3d, 3> v = {mesh.vertices[tri[0]].cast<double>(),
                                      mesh.vertices[tri[1]].cast<double>(),
                                      mesh.vertices[tri[2]].cast<double>()};
      Bounds& b = planes[t];
      b.normal = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
      b.offset = b.normal.dot(v[0]);
      for (std::size_t e = 0; e < 3; ++e) {
        const Vec3d edge = v[(e + 1) % 3] - v[e];
        Vec3d m = edge.cross(b.normal);  // points away from the triangle for CCW corners
        const double length = m.norm();
        if (length > 0) m /= length;
        if (m.dot(v[(e + 2) % 3] - v[e]) > 0) m = -m;
        b.edgeNormal[e] = m;
        b.edgeOffset[e] = m.dot(v[e]) + 1e-9;
      }
    }
  });
  // The same bounds in float, one cache line per triangle, for the first look at a candidate.
  using QuickBounds = std::array<float, 16>;
  std::vector<QuickBounds> quick(planes.size());
  for (std::size_t t = 0; t < planes.size(); ++t) {
    const Bounds& b = planes[t];
    QuickBounds& qb = quick[t];
    for (int k = 0; k < 3; ++k) qb[std::size_t(k)] = float(b.normal[k]);
    qb[3] = float(b.offset);
    for (std::size_t e = 0; e < 3; ++e) {
      for (int k = 0; k < 3; ++k) qb[4 + 4 * e + std::size_t(k)] = float(b.edgeNormal[e][k]);
      qb[7 + 4 * e] = float(b.edgeOffset[e]);
    }
  }
  // Each triangle registered in the occupied cells it can be the nearest for: within its
  // bounding box grown by the reach, and near its plane.
  const float halfDiagonal = 0.5f * kCellM * std::sqrt(3.0f);
  const float grown = reach + 2 * kTieM;
  tbb::enumerable_thread_specific<std::vector<std::pair<std::uint32_t, std::uint32_t>>> pairs;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 64), [&](const auto& r) {
        auto& mine = pairs.local();
        for (std::size_t t = r.begin(); t != r.end(); ++t) {
          const Triangle& tri = mesh.triangles[t];
          const Vec3f& a = mesh.vertices[tri[0]];
          const Vec3f& b = mesh.vertices[tri[1]];
          const Vec3f& c = mesh.vertices[tri[2]];
          const Vec3f boxLo = a.cwiseMin(b).cwiseMin(c) - Vec3f::Constant(grown);
          const Vec3f boxHi = a.cwiseMax(b).cwiseMax(c) + Vec3f::Constant(grown);
          if ((boxHi.array() < lo.array()).any() || (boxLo.array() > hi.array()).any()) continue;
          const Bounds& bounds = planes[t];
          for (int z = cellCoordinate(boxLo.z(), 2); z <= cellCoordinate(boxHi.z(), 2); ++z)
            for (int y = cellCoordinate(boxLo.y(), 1); y <= cellCoordinate(boxHi.y(), 1); ++y)
              for (int x = cellCoordinate(boxLo.x(), 0); x <= cellCoordinate(boxHi.x(), 0); ++x) {
                const std::size_t cell = cellIndex(x, y, z);
                if (!occupied(cell)) continue;
                const Vec3f centre =
                    lo + (Vec3f(float(x), float(y), float(z)) + Vec3f::Constant(0.5f)) * kCellM;
                if (bounds.below(centre.cast<double>()) > double(grown + halfDiagonal)) continue;
                mine.emplace_back(std::uint32_t(cell), std::uint32_t(t));
              }
        }
      });
  std::vector<std::uint32_t> candidateStart(pointStart.size(), 0);
  for (const auto& mine : pairs)
    for (const auto& [cell, t] : mine) ++candidateStart[cell + 1];
  for (std::size_t c = 0; c + 1 < candidateStart.size(); ++c)
    candidateStart[c + 1] += candidateStart[c];
  std::vector<std::uint32_t> candidates(candidateStart.back());
  {
    std::vector<std::uint32_t> next(candidateStart.begin(), candidateStart.end() - 1);
    for (const auto& mine : pairs)
      for (const auto& [cell, t] : mine) candidates[next[cell]++] = t;
  }
  std::vector<std::uint32_t> cells;
  for (std::size_t c = 0; c + 1 < pointStart.size(); ++c)
    if (occupied(c)) cells.push_back(std::uint32_t(c));
  // The points gathered in cell order (the searches then read them in sequence).
  std::vector<Vec3f> sorted(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16384), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) sorted[k] = points[order[k]];
  });
  // The answers in cell order, in storage that is not cleared first (each slot written is
  // marked in `state`): 1 found, 2 beyond the reach.
  struct Hit {
    Vec3f point;
    float distance;
    std::uint32_t triangle;
    bool opposedTie;
  };
  const std::unique_ptr<Hit[]> found(new Hit[points.size()]);
  std::vector<std::uint8_t> state(points.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.size(), 64), [&](const auto& r) {
    if (progress.cancelled()) return;
    // The cell's candidate bounds component by component, and each point's squared lower
    // bound to every candidate: a loop without branches, which the compiler vectorises.
    std::vector<float> soa, below;
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const std::uint32_t cell = cells[k];
      const std::uint32_t* list = candidates.data() + candidateStart[cell];
      const std::uint32_t listSize = candidateStart[cell + 1] - candidateStart[cell];
      soa.resize(16 * std::size_t(listSize));
      below.resize(listSize);
      for (std::uint32_t j = 0; j < listSize; ++j)
        for (std::size_t c = 0; c < 16; ++c) soa[c * listSize + j] = quick[list[j]][c];
      std::uint32_t previous = kNoTriangle;  // where in the list the last point's answer is
      for (std::uint32_t at = pointStart[cell]; at < pointStart[cell + 1]; ++at) {
        const Vec3f& q = sorted[at];
        const Vec3d qd = q.cast<double>();
        lowerBounds(soa.data(), listSize, q, below.data());
        ClosestPoint best;
        int bestSide = 0;
        std::array<std::pair<float, int>, 16> near;  // only the first nearCount are read
        std::size_t nearCount = 0;
        std::uint32_t bestAt = kNoTriangle;
        const auto test = [&](std::uint32_t j) {
          const std::uint32_t t = list[j];
          // A first look in float (with a margin for its rounding), then in double.
          const float quickLimit = best.distance + kTieM + kFloatMarginM;
          if (below[j] > quickLimit * quickLimit) return;
          const Bounds& bounds = planes[t];
          const double limit = double(best.distance + kTieM);
          const double above = bounds.normal.dot(qd) - bounds.offset;
          double outside = -1;
          for (std::size_t e = 0; e < 3; ++e)
            outside = std::max(outside, bounds.edgeNormal[e].dot(qd) - bounds.edgeOffset[e]);
          const double beyond = std::max(0.0, outside);
          if (above * above + beyond * beyond > limit * limit) return;
          const Triangle& tri = mesh.triangles[t];
          const Vec3f& a = mesh.vertices[tri[0]];
          const Vec3f& b = mesh.vertices[tri[1]];
          const Vec3f& c = mesh.vertices[tri[2]];
          // Over the triangle's inside the nearest point is the foot of the perpendicular;
          // elsewhere it lies on an edge or a corner.
          const Vec3f p = outside <= 0 ? Vec3f((qd - above * bounds.normal).cast<float>())
                                       : closestPointOnTriangle(q, a, b, c);
          const float d = outside <= 0 ? float(std::fabs(above)) : (p - q).norm();
          if (d > best.distance + kTieM) return;
          const float along = (b - a).cross(c - a).dot(q - p);
          const int side = outside <= 0 ? (above > 0   ? 1
                                           : above < 0 ? -1
                                                       : 0)
                                        : (along > 0   ? 1
                                           : along < 0 ? -1
                                                       : 0);
          near[nearCount++ % near.size()] = {d, side};
          if (d < best.distance) {
            best.point = p;
            best.distance = d;
            best.triangle = t;
            bestAt = j;
            bestSide = side;
          }
        };
        if (previous != kNoTriangle) test(previous);
        for (std::uint32_t j = 0; j < listSize; ++j)
          if (j != previous) test(j);
        if (!(best.distance <= reach)) {
          state[at] = 2;  // the answer, if any, lies beyond the reach
          continue;
        }
        previous = bestAt;
        if (!(best.distance < maxDistanceM)) continue;
        for (std::size_t n = 0; n < std::min(nearCount, near.size()); ++n)
          if (near[n].first <= best.distance + kTieM && near[n].second != 0 &&
              near[n].second != bestSide)
            best.opposedTie = true;
        found[at] = {best.point, best.distance, best.triangle, best.opposedTie};
        state[at] = 1;
      }
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16384), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      if (state[k] == 2 && maxDistanceM > reach) {
        byEmbree(order[k]);
      } else if (state[k] == 1) {
        ClosestPoint& c = out[order[k]];
        c.point = found[k].point;
        c.distance = found[k].distance;
        c.triangle = found[k].triangle;
        c.opposedTie = found[k].opposedTie;
      }
    }
  });
  return out;
}

std::vector<PointDeviation> pointDeviations(const RayScene& scene,
                                            const std::vector<std::uint32_t>& triangleElement,
                                            const std::vector<Vec3f>& points,
                                            const DeviationOptions& options,
                                            const Progress& progress) {
  progress.update("measuring deviations", 0.0);
  const std::vector<ClosestPoint> nearest =
      closestTriangles(scene, points, options.maxDistanceM, progress);
  std::vector<PointDeviation> out(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16384), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const ClosestPoint& c = nearest[i];
      if (!c.found()) continue;
      PointDeviation& d = out[i];
      d.triangle = c.triangle;
      d.element = c.triangle < triangleElement.size() ? triangleElement[c.triangle] : kNoElement;
      const Vec3f offset = points[i] - c.point;
      const float along = offset.dot(scene.unitNormal(c.triangle));
      d.signedM = along < 0 ? -c.distance : c.distance;
      d.signDefined = !c.opposedTie &&
                      (c.distance < 1e-6f || std::fabs(along) >= options.signedCos * offset.norm());
    }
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
