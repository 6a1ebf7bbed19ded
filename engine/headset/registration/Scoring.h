#pragma once
// How well a pose explains a scan against a model cloud: the measures that rank registration
// candidates and decide their status. All clouds are in the frames the pose maps between
// (levelled scan -> pack), metres.

#include <utility>
#include <vector>

#include "headset/geometry/PointCloud.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {

/// `m` applied to `p` (column-vector convention).
Vec3f transformPoint(const Eigen::Matrix4f& m, const Vec3f& p);

/// Share of `points` (moved by `pose`) with a grid point within `distanceM`.
double shareWithin(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                   const RadiusGrid& grid, float distanceM);

/// Share of `points` (moved by `pose`) with a grid point within `distanceM`, and the RMS
/// distance of those points to their nearest grid point.
std::pair<double, double> fitnessOf(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                                    const RadiusGrid& grid, float distanceM);

/// Share of the model points within `gateM` (horizontally) of `centre` that have a moved scan
/// point within `distanceM`: how much of what the room should show the scan did show.
double coverageOf(const std::vector<Vec3f>& modelPoints, const RadiusGrid& scanGrid,
                  const Vec3f& centre, float gateM, float distanceM);

/// Every `stride`-th point, with the stride chosen to keep about `count` points.
std::vector<Vec3f> stridedSubset(const std::vector<Vec3f>& points, int count);

}  // namespace plumb
