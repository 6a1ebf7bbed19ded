#pragma once
// Figures of an element's surface beyond its point deviations: flatness under a straightedge,
// how much of its visible area the capture covered, and how far the registration's own
// uncertainty moves it.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "desktop/raycast/RayScene.h"

namespace plumb {

/// Flatness of a face in the manner of DIN 18202 Table 3: the largest gap between the face and a
/// straightedge whose supports lie `spacingM` apart, laid along the face's two in-plane axes.
/// The face is sampled in cells (the median deviation of the points in each); `noiseM` is how
/// large a gap the cells' own scatter alone would show, so a gap counts only beyond it.
struct Flatness {
  double gapM = -1;  ///< < 0: too few placements to measure.
  double noiseM = 0;
  std::size_t placements = 0;
};

/// `points` on one element with their signed deviations and the unit normal of the nearest
/// triangle of each; the face measured is the largest group of points sharing a plane.
Flatness straightedgeFlatness(const std::vector<Vec3f>& points,
                              const std::vector<float>& deviationsM,
                              const std::vector<Vec3f>& normals, double spacingM,
                              double cellM = 0.1);

/// What a flatness measurement says against a limit (DIN 18202 Table 3, `limitM` > 0).
enum class FlatnessVerdict {
  NotJudged,  ///< No limit, or too few placements.
  Flat,       ///< The gap is within the limit and the noise.
  Doubtful,   ///< Beyond limit + noise, but not by enough to flag: see below.
  NotFlat,    ///< Beyond the limit by more than the measurement's doubt.
};
/// A gap must clear the limit by the noise; when the noise is larger than the limit itself (a
/// far or grazing face: the scan cannot resolve that limit), by twice the noise.
FlatnessVerdict flatnessVerdict(const Flatness& flatness, double limitM);

/// How far an element stands from its design position, as one displacement: each face its
/// points see (grouped by the normals of their nearest triangles) gives the median deviation
/// along its normal, and the displacement is the least-squares fit to those (weighted by
/// points). A face seen alone fixes only the displacement along its normal; a column seen on two
/// sides fixes it in plan. Directions no face constrains stay zero.
Vec3d elementDisplacement(const std::vector<Vec3f>& normals, const std::vector<float>& deviationsM);

/// Covariance of a small pose correction (rotation about `centre`, then translation; 6x6,
/// radians and metres) from point-to-plane correspondences: sigma^2 (J^T J)^-1, with sigma the
/// robust scatter of the residuals and one correspondence per `voxelM` cube (neighbouring
/// samples of one surface are not independent).
struct PoseUncertainty {
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  /// The pseudo-inverse of the information (zero along unconstrained directions).
  Eigen::Matrix<double, 6, 6> inverseInformation = Eigen::Matrix<double, 6, 6>::Zero();
  Vec3d centre = Vec3d::Zero();
  double residualSigmaM = 0;
  std::size_t correspondences = 0;
  /// Per element (when elements were given), the sum of its correspondences' Jacobians.
  std::unordered_map<std::uint32_t, Eigen::Matrix<double, 6, 1>> elementJacobians;
  /// Standard deviation of the displacement, along `normal`, of a surface at `at`.
  double sigmaAlong(const Vec3d& at, const Vec3d& normal) const;
  /// How much of a displacement of `element` (a surface at `at` facing `normal`) a fit of the
  /// pose to these correspondences would take up itself: 0 when other surfaces fix that
  /// direction, near 1 when the element alone does (its deviation would move the pose, and it
  /// would look in place).
  double absorbedShare(std::uint32_t element, const Vec3d& at, const Vec3d& normal) const;
};

/// `elements` (one per point, or empty) names the element of each correspondence.
PoseUncertainty poseUncertainty(const std::vector<Vec3f>& points, const std::vector<Vec3f>& normals,
                                const std::vector<float>& residualsM,
                                const std::vector<std::uint32_t>& elements = {},
                                float voxelM = 0.1f);

/// Of an element's surface, the area a sensor at `viewpoints` could see within `rangeM` (line of
/// sight clear of the model), and the part of it with a captured point within `sampleM`.
struct VisibleArea {
  double visibleM2 = 0;
  double observedM2 = 0;
};

/// `elementPoints[e]`: the captured points given to element e (one entry per element of the
/// model). The surfaces are sampled every `sampleM`.
std::vector<VisibleArea> visibleAreas(const RayScene& scene,
                                      const std::vector<std::uint32_t>& triangleElement,
                                      const std::vector<std::vector<Vec3f>>& elementPoints,
                                      const std::vector<Vec3f>& viewpoints, float rangeM,
                                      float sampleM = 0.1f);

}  // namespace plumb
