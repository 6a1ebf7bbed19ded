#pragma once
// As-built against as-designed, point by point: the signed distance of every captured point to
// the nearest model triangle, and the BIM element that triangle belongs to.
//
// Sign convention: positive in front of the surface, on the side its counter-clockwise normal
// faces. Plumb's shells face the rooms, so positive means the as-built surface stands out into
// the navigable space (a wall built too thick, a duct hung too low); negative means it lies
// behind the designed surface. This is CloudCompare's C2M convention (sign from the nearest
// triangle's winding), against which tests/engine/desktop/DeviationCloudCompareTest checks it.

#include <cstdint>
#include <vector>

#include "desktop/raycast/RayScene.h"
#include "headset/common/Progress.h"

namespace plumb {

constexpr std::uint32_t kNoElement = 0xFFFFFFFFu;

struct PointDeviation {
  float signedM = 0;                     ///< Signed distance to the nearest triangle, metres.
  std::uint32_t triangle = kNoTriangle;  ///< kNoTriangle when nothing lies within the limit.
  std::uint32_t element = kNoElement;
  /// False where the nearest triangle's winding does not fix the side: the nearest point lies on
  /// an edge or corner (the offset leaves the surface obliquely), or another face as near sees
  /// the point from its other side (a wall standing on a slab).
  bool signDefined = false;
};

struct DeviationOptions {
  float maxDistanceM = 1.0f;  ///< Points farther than this from every triangle have none.
  /// The sign is defined when the offset to the nearest point is within this angle of the
  /// triangle's normal (cosine).
  float signedCos = 0.9f;
};

/// Deviations of `points` (in the mesh's frame: BIM minus Model::origin) against `scene`, whose
/// triangle t belongs to element `triangleElement[t]`. Runs on all cores; `progress` reports
/// and can cancel.
std::vector<PointDeviation> pointDeviations(const RayScene& scene,
                                            const std::vector<std::uint32_t>& triangleElement,
                                            const std::vector<Vec3f>& points,
                                            const DeviationOptions& options = {},
                                            const Progress& progress = {});

/// The nearest point of `scene` to every point, within `maxDistanceM` (not found beyond): the
/// same answers as RayScene::closest, found cell by cell.
std::vector<ClosestPoint> closestTriangles(const RayScene& scene, const std::vector<Vec3f>& points,
                                           float maxDistanceM, const Progress& progress = {});

/// Figures of one element over the points nearest to it.
struct ElementDeviation {
  std::size_t points = 0;
  double meanAbsM = 0, medianAbsM = 0, p95AbsM = 0, maxAbsM = 0;
  double biasM = 0;  ///< Mean signed deviation.
};

/// Per element (indexed like the model's elements), from `deviations`.
std::vector<ElementDeviation> elementDeviations(const std::vector<PointDeviation>& deviations,
                                                std::size_t elementCount);

}  // namespace plumb
