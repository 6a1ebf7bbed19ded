#include "headset/registration/Scoring.h"

#include <algorithm>
#include <cmath>

namespace plumb {

double harmonicMean(double a, double b) {
  return a + b > 0 ? 2 * a * b / (a + b) : 0.0;
}

Vec3f transformPoint(const Eigen::Matrix4f& m, const Vec3f& p) {
  return m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>();
}

std::size_t countWithinBeating(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                               const RadiusGrid& grid, float distanceM, std::size_t beat) {
  std::size_t inliers = 0;
  const std::size_t n = points.size();
  for (std::size_t k = 0; k < n; ++k) {
    inliers += grid.anyWithin(transformPoint(pose, points[k]), distanceM) ? 1 : 0;
    if ((k & 31) == 31 && inliers + (n - k - 1) <= beat) return inliers;
  }
  return inliers;
}

double shareWithin(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                   const RadiusGrid& grid, float distanceM) {
  if (points.empty()) return 0.0;
  // Nothing to beat: the count runs to the end (it stops early only at 0 with none left).
  return double(countWithinBeating(points, pose, grid, distanceM, 0)) / double(points.size());
}

Fitness fitnessOf(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                  const SurfaceCloud& model, float distanceM, const SurfaceTolerance& tightM,
                  const std::function<bool(const Vec3f&)>& elsewhere) {
  Fitness out;
  if (points.empty()) return out;
  std::size_t inliers = 0, tight = 0;
  double squared = 0;
  const float r2 = distanceM * distanceM;
  for (const Vec3f& p : points) {
    const Vec3f moved = transformPoint(pose, p);
    float best = r2;
    std::uint32_t nearest = 0;
    bool found = false;
    model.grid.forEachWithin(moved, distanceM, [&](std::uint32_t i, float d2) {
      if (d2 < best) {
        best = d2;
        nearest = i;
        found = true;
      }
    });
    const bool onRoom =
        found && best <= tightM.reachM * tightM.reachM &&
        std::fabs(model.normals[nearest].dot(moved - model.points[nearest])) <= tightM.planeM;
    if (!onRoom && elsewhere && elsewhere(moved)) {
      ++inliers;
      ++tight;
      continue;
    }
    if (!found) continue;
    ++inliers;
    squared += best;
    tight += onRoom ? 1 : 0;
  }
  const auto n = double(points.size());
  out.share = double(inliers) / n;
  out.rmse = inliers ? std::sqrt(squared / double(inliers)) : 0.0;
  out.tightShare = double(tight) / n;
  return out;
}

ExclusiveSupport exclusiveSupport(const std::vector<Vec3f>& points, const Eigen::Matrix4f& first,
                                  const RadiusGrid& firstGrid, const Eigen::Matrix4f& second,
                                  const RadiusGrid& secondGrid, float distanceM,
                                  const std::function<bool(const Vec3f&)>& firstElsewhere,
                                  const std::function<bool(const Vec3f&)>& secondElsewhere) {
  ExclusiveSupport out;
  if (points.empty()) return out;
  const auto explains = [&](const RadiusGrid& grid, const Vec3f& q,
                            const std::function<bool(const Vec3f&)>& elsewhere) {
    return grid.anyWithin(q, distanceM) || (elsewhere && elsewhere(q));
  };
  std::size_t firstOnly = 0, secondOnly = 0;
  for (const Vec3f& p : points) {
    const bool onFirst = explains(firstGrid, transformPoint(first, p), firstElsewhere);
    const bool onSecond = explains(secondGrid, transformPoint(second, p), secondElsewhere);
    firstOnly += onFirst && !onSecond ? 1 : 0;
    secondOnly += onSecond && !onFirst ? 1 : 0;
  }
  out.firstOnly = double(firstOnly) / double(points.size());
  out.secondOnly = double(secondOnly) / double(points.size());
  return out;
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

namespace {

/// True when the line from `origin` to `end` crosses a model surface facing it, between nearM
/// from the origin and marginM before the end.
bool lineBlocked(const Vec3f& origin, const Vec3f& end, const SurfaceCloud& model,
                 const SightLineOptions& options) {
  const Vec3f line = end - origin;
  const float length = line.norm();
  if (length <= options.nearM + options.marginM) return false;
  const Vec3f direction = line / length;
  bool blocked = false;
  for (float t = options.nearM; t < length - options.marginM && !blocked; t += options.stepM) {
    model.grid.forEachWithin(origin + t * direction, options.radiusM, [&](std::uint32_t i, float) {
      if (std::fabs(model.normals[i].dot(direction)) >= options.minFacing) blocked = true;
    });
  }
  return blocked;
}

/// True when a point of `scanGrid` lies on the surface through `q` with normal `n`, within
/// `tolerance`.
bool surfaceShown(const RadiusGrid& scanGrid, const Vec3f& q, const Vec3f& n,
                  const SurfaceTolerance& tolerance) {
  bool shown = false;
  const std::vector<Vec3f>& scan = scanGrid.points();
  scanGrid.forEachWithin(q, tolerance.reachM, [&](std::uint32_t i, float) {
    if (!shown && std::fabs(n.dot(scan[i] - q)) <= tolerance.planeM) shown = true;
  });
  return shown;
}

}  // namespace

double visibleCoverage(const SurfaceCloud& model, const RadiusGrid& scanGrid,
                       const Eigen::Matrix4f& scanFromModel, const Vec3f& origin, float rangeM,
                       const SurfaceTolerance& shown, int samples, const SightLineOptions& options,
                       const ViewedDirections* viewed, const ScanDepthMap* hiddenBy) {
  std::vector<std::uint32_t> inRange;
  const float r2 = rangeM * rangeM;
  const Eigen::Matrix3f toScan = scanFromModel.topLeftCorner<3, 3>();
  for (std::uint32_t i = 0; i < model.points.size(); ++i) {
    const Vec3f toOrigin = origin - model.points[i];
    // In range, its surface turned toward the sensor, and where the capture looked.
    if (toOrigin.squaredNorm() > r2 || model.normals[i].dot(toOrigin) <= 0) continue;
    if (viewed && !viewed->contains(toScan * -toOrigin)) continue;
    inRange.push_back(i);
  }
  const std::size_t stride =
      std::max<std::size_t>(1, inRange.size() / std::size_t(std::max(1, samples)));
  std::size_t visible = 0, seen = 0;
  for (std::size_t k = 0; k < inRange.size(); k += stride) {
    const Vec3f& q = model.points[inRange[k]];
    if (lineBlocked(origin, q, model, options)) continue;
    const Vec3f inScan = transformPoint(scanFromModel, q);
    const bool shownHere =
        surfaceShown(scanGrid, inScan, toScan * model.normals[inRange[k]], shown);
    if (!shownHere && hiddenBy && hiddenBy->hides(inScan)) continue;
    ++visible;
    seen += shownHere ? 1 : 0;
  }
  return visible ? double(seen) / double(visible) : 0.0;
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
