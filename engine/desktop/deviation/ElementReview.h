#pragma once
// Element by element, what a registered capture says of the building as built: the deviation
// figures of the points on each element, how much of what the sensor should have seen of it
// was there, and a verdict.
//
// Every captured point is checked along its own sight line (from the sensor position that saw
// it): the model predicts which element the line should meet first. The line counts as seeing
// that element when the point lies on it (within `bandM`), and as passing through it when the
// point lies well beyond it: the element is not there. Points are then given to their nearest
// element (see pointDeviations) for the figures.

#include <map>
#include <string>
#include <vector>

#include "desktop/deviation/PointDeviation.h"

namespace plumb {

enum class ElementStatus { Within, OutOfTolerance, NotObserved, Missing, Uncertain };
const char* elementStatusName(ElementStatus status);  ///< "within", "out of tolerance", ...

struct ReviewOptions {
  float bandM = 0.15f;        ///< Points this close to an element are its points.
  float throughM = 0.10f;     ///< A point this far beyond the predicted element passed through it.
  std::size_t minRays = 30;   ///< Fewer sight lines meant for an element: not observed.
  double missingShare = 0.5;  ///< Share of its sight lines passing through it: missing.
  /// Registration uncertainty: a deviation within this of the tolerance is uncertain.
  double uncertaintyM = 0.005;
  double defaultToleranceM = 0.02;
  /// Tolerance of the robust deviation (median signed distance) by IFC type.
  std::map<std::string, double> toleranceByType = {{"IfcWall", 0.015},
                                                   {"IfcWallStandardCase", 0.015},
                                                   {"IfcColumn", 0.01},
                                                   {"IfcSlab", 0.015},
                                                   {"IfcBeam", 0.015}};
};

struct ElementReview {
  ElementDeviation figures;      ///< Of the element's points within bandM.
  double medianSignedM = 0;      ///< The robust deviation the verdict is made on.
  std::size_t expectedRays = 0;  ///< Sight lines whose first model element it is.
  std::size_t seenRays = 0;      ///< Of those, ending on it.
  std::size_t throughRays = 0;   ///< Of those, ending well beyond it.
  double observedShare = 0;      ///< seenRays / expectedRays.
  double toleranceM = 0;
  ElementStatus status = ElementStatus::NotObserved;
};

/// Captured points far from every element, grouped: clutter, or work the model does not show.
struct UnexpectedCluster {
  Vec3f centroid = Vec3f::Zero();  ///< Mesh frame.
  Vec3f boundsMin = Vec3f::Zero(), boundsMax = Vec3f::Zero();
  std::size_t points = 0;
};

struct CaptureReview {
  std::vector<ElementReview> elements;        ///< Indexed like the model's elements.
  std::vector<UnexpectedCluster> unexpected;  ///< Largest first.
  std::vector<PointDeviation> points;         ///< Per input point (none beyond bandM).
};

struct ClusterOptions {
  float voxelM = 0.10f;        ///< Points in touching voxels of this size are one cluster.
  std::size_t minPoints = 50;  ///< Smaller groups are noise.
};

/// `points` and `viewpoints` (one per point) in the mesh frame (BIM minus Model::origin), after
/// registration.
CaptureReview reviewCapture(const Model& model, const RayScene& scene,
                            const std::vector<Vec3f>& points, const std::vector<Vec3f>& viewpoints,
                            const ReviewOptions& options = {}, const ClusterOptions& clusters = {},
                            const Progress& progress = {});

}  // namespace plumb
