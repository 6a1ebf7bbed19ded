#pragma once
// How well a pose explains a scan against a model cloud: the measures that rank registration
// candidates and decide their status. All clouds are in the frames the pose maps between
// (scan frame -> pack), metres.

#include <functional>
#include <utility>
#include <vector>

#include "headset/geometry/PointCloud.h"
#include "headset/registration/ScanDepthMap.h"
#include "headset/registration/ViewedDirections.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {

/// 2ab / (a + b), 0 when both are 0: the two-sided score of a fitness and a coverage.
double harmonicMean(double a, double b);

/// `m` applied to `p` (column-vector convention).
Vec3f transformPoint(const Eigen::Matrix4f& m, const Vec3f& p);

/// Share of `points` (moved by `pose`) with a grid point within `distanceM`.
double shareWithin(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                   const RadiusGrid& grid, float distanceM);

/// How many of `points` (moved by `pose`) have a grid point within `distanceM`, when that is
/// more than `beat`; otherwise some count <= `beat` (the count stops as soon as the remaining
/// points cannot pass `beat`).
std::size_t countWithinBeating(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                               const RadiusGrid& grid, float distanceM, std::size_t beat);

/// A model surface as registration sees it: points with unit normals and a grid over them.
struct SurfaceCloud {
  const std::vector<Vec3f>& points;
  const std::vector<Vec3f>& normals;
  const RadiusGrid& grid;
};

/// When a point lies on a surface: a sample of it within reachM (about the sampling spacing),
/// and within planeM of the plane through that sample, along its normal.
struct SurfaceTolerance {
  float reachM = 0;
  float planeM = 0;
};

struct Fitness {
  double share = 0;       ///< Of the points with a grid point within the distance.
  double rmse = 0;        ///< RMS distance of those to their nearest grid point, metres.
  double tightShare = 0;  ///< Of the points with a grid point within the tight distance.
};

/// How well `points` (moved by `pose`) lie on `model`, in one pass: the share with a model
/// point within `distanceM`, and the share whose nearest model point is within `tight` of
/// it (reach, and plane along that point's normal; tight.reachM <= distanceM). Along the
/// normal, because the model is sampled about as finely as the tight distance: a scan point
/// on the surface may lie farther than that from every sample.
///
/// With `elsewhere`, a point on no surface of `model` that `elsewhere` says lies on the rest
/// of the building (given the moved point) counts as on the model, at both distances: a room
/// is searched alone, but what the scan saw through its door is the building too.
Fitness fitnessOf(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                  const SurfaceCloud& model, float distanceM, const SurfaceTolerance& tight,
                  const std::function<bool(const Vec3f&)>& elsewhere = {});

/// What each of two poses explains that the other does not, as shares of the points.
struct ExclusiveSupport {
  double firstOnly = 0;   ///< On the first pose's model within the distance, not the second's.
  double secondOnly = 0;  ///< The reverse.
};

/// The points that lie on one pose's model and not on the other's: where two poses that fit
/// about as well disagree, and which of them the disagreement favours. Each pose maps
/// `points` into its own grid's frame (two rooms, or one room twice). With `firstElsewhere`
/// and `secondElsewhere`, a moved point that another part of the building explains (the
/// corridor seen through a door) counts as explained by that pose too, as in fitnessOf.
ExclusiveSupport exclusiveSupport(const std::vector<Vec3f>& points, const Eigen::Matrix4f& first,
                                  const RadiusGrid& firstGrid, const Eigen::Matrix4f& second,
                                  const RadiusGrid& secondGrid, float distanceM,
                                  const std::function<bool(const Vec3f&)>& firstElsewhere = {},
                                  const std::function<bool(const Vec3f&)>& secondElsewhere = {});

/// Share of the model points within `gateM` (horizontally) of `centre` that have a moved scan
/// point within `distanceM`: how much of what the room should show the scan did show.
double coverageOf(const std::vector<Vec3f>& modelPoints, const RadiusGrid& scanGrid,
                  const Vec3f& centre, float gateM, float distanceM);

struct SightLineOptions {
  float stepM = 0.075f;    ///< Sampling step along a sight line (the base voxel).
  float radiusM = 0.075f;  ///< A model point this close to a sample blocks the line.
  float marginM = 0.25f;   ///< Surfaces this close before the line's end do not block it.
  float nearM = 0.3f;      ///< Samples closer than this to the sensor are skipped.
  float minFacing = 0.3f;  ///< |cos| between the line and a blocking surface's normal.
};

/// Share of the model that the sensor at `origin` could see (within `rangeM`, facing it, and
/// with a clear line of sight past the other model surfaces) that the scan shows: a scan
/// point of `scanGrid` on its surface within `shown`. `scanGrid` is in the scan frame:
/// `scanFromModel` maps model points into it. About `samples` model points are tested. With
/// `viewed`, only model points in the directions the capture looked in count (in the scan frame,
/// from the headset). With `hiddenBy`, a model point that a scan point stands in front of (a
/// crate, a person, a wall built nearer) is hidden and does not count either.
double visibleCoverage(const SurfaceCloud& model, const RadiusGrid& scanGrid,
                       const Eigen::Matrix4f& scanFromModel, const Vec3f& origin, float rangeM,
                       const SurfaceTolerance& shown, int samples,
                       const SightLineOptions& options = {},
                       const ViewedDirections* viewed = nullptr,
                       const ScanDepthMap* hiddenBy = nullptr);

/// Every `stride`-th point, with the stride chosen to keep about `count` points.
std::vector<Vec3f> stridedSubset(const std::vector<Vec3f>& points, int count);

}  // namespace plumb
