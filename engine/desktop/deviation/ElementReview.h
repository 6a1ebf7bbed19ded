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

#include "desktop/deviation/ElementSurface.h"
#include "desktop/deviation/PointDeviation.h"
#include "desktop/deviation/Tolerances.h"

namespace plumb {

enum class ElementStatus { Within, OutOfTolerance, NotObserved, Missing, Uncertain };
const char* elementStatusName(ElementStatus status);  ///< "within", "out of tolerance", ...

struct ReviewOptions {
  float bandM = 0.15f;  ///< Points this close to an element are its points.
  /// A point this far beyond the predicted element, across its surface, passed through it.
  float throughM = 0.10f;
  std::size_t minRays = 30;   ///< Fewer sight lines meant for an element: not observed.
  double missingShare = 0.5;  ///< Share of its sight lines passing through it: missing.
  /// Limits of the robust deviation (median signed distance) and of flatness, by IFC type.
  TolerancePreset tolerances = tolerancePreset("din18202");
  /// The registration uncertainty of an element (two standard deviations of its displacement
  /// along its normal, from the capture's own point-to-plane information) is at least this.
  double minUncertaintyM = 0.005;
  /// An element that carries more than this share of the pose along its normal cannot be
  /// confirmed in place: a deviation of its own would have moved the registration with it.
  double maxAbsorbedShare = 0.65;
  /// Points seen more obliquely than this (cosine of the incidence angle) do not count toward an
  /// element's position.
  float minIncidenceCos = 0.4f;
  double flatnessSpacingM = 1.0;  ///< Straightedge support spacing of the flatness figure.
  /// Points farther than this from the element's median deviation are not part of its
  /// surface's flatness.
  double flatnessWindowM = 0.04;
  float visibleRangeM = 3.5f;  ///< Sensor range for the visible area (fusion's range gate).
  float areaSampleM = 0.1f;    ///< Surface sampling of the visible area.
};

struct ElementReview {
  ElementDeviation figures;  ///< Of the element's points within bandM.
  double medianSignedM = 0;  ///< Median signed distance of its points.
  /// Its displacement from the design (see elementDisplacement), mesh frame.
  Vec3d displacementM = Vec3d::Zero();
  double positionDeviationM = 0;  ///< |displacementM|: what the position tolerance is checked on.
  std::size_t expectedRays = 0;   ///< Sight lines whose first model element it is.
  std::size_t throughRays = 0;    ///< Of those, ending well beyond it.
  double visibleAreaM2 = 0;   ///< Of its surface, what the sensor could see (in range, unoccluded).
  double observedAreaM2 = 0;  ///< Of that, the part with captured points.
  double observedShare = 0;   ///< observedAreaM2 / visibleAreaM2.
  double nominalSizeM = 0;    ///< Its largest extent: the size DIN 18202 Table 1 reads.
  double toleranceM = 0;
  std::string toleranceBasis;
  Flatness flatness;          ///< Over flatnessSpacingM; gapM < 0 when not measured.
  double flatnessLimitM = 0;  ///< 0: no flatness check for this type.
  /// Two standard deviations of the element's displacement along its normal that the
  /// registration alone could cause.
  double uncertaintyM = 0;
  /// Of a displacement of this element along its normal, the share the registration would
  /// take up itself (see PoseUncertainty::absorbedShare).
  double absorbedShare = 0;
  ElementStatus status = ElementStatus::NotObserved;
};

/// Captured points far from every element, grouped: clutter, or work the model does not show.
struct UnexpectedCluster {
  Vec3f centroid = Vec3f::Zero();  ///< Mesh frame.
  Vec3f boundsMin = Vec3f::Zero(), boundsMax = Vec3f::Zero();
  std::size_t points = 0;
  /// The element nearest its lowest point (what it stands on or against); kNoElement if none
  /// lies within 5 m.
  std::uint32_t nearestElement = kNoElement;
};

struct CaptureReview {
  std::vector<ElementReview> elements;        ///< Indexed like the model's elements.
  std::vector<UnexpectedCluster> unexpected;  ///< Largest first.
  std::vector<PointDeviation> points;         ///< Per input point (none beyond bandM).
  PoseUncertainty registration;               ///< Of the pose the capture was placed with.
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
