#pragma once
// Multi-scale point-to-plane ICP with radius annealing (METHOD.md section 5).
//
// Phases run from a large correspondence radius (to maximise overlap from a rough pose) down to
// a fine one (to lock edges and reject noise and temporary objects): by default 3.0, 3.0, 1.2
// and 0.5 x the base voxel. Each iteration pairs every source point with its nearest target
// point within the phase radius and solves the linearised point-to-plane problem for a full
// 6-DoF update.

#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

struct IcpPhase {
  float radiusM;
  int maxIterations;
};

struct IcpOptions {
  std::vector<IcpPhase> phases;  ///< Empty: multiScalePhases(0.075).
  double convergence = 1e-4;     ///< Stop a phase when the update (rad + m) falls below this.
  /// > 0: each pair is weighted by Geman-McClure with this scale (metres), (s^2 / (s^2 + r^2))^2
  /// of its point-to-plane residual r, so that a surface built off its design position (a
  /// moved wall) is an outlier to the pose, not a force on it. 0: least squares.
  float robustScaleM = 0;
  /// Empty, or per source point the unit direction from it to the sensor that saw it (source
  /// frame): then a point pairs only with target points whose normal faces that sensor. Where
  /// the target holds both faces of a wall (two rooms' shells), a scan point displaced by half
  /// the wall's thickness would otherwise pair with the far face, which it cannot have seen.
  std::vector<Vec3f> sourceToSensor;
};

/// The METHOD.md schedule for a base voxel: 3.0, 3.0, 1.2, 0.5 x base.
std::vector<IcpPhase> multiScalePhases(float baseM);

struct IcpResult {
  Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();  ///< target <- source
  double fitness = 0;     ///< Share of source points paired in the last phase.
  double inlierRmse = 0;  ///< RMS point-to-point distance of those pairs, metres.
  int iterations = 0;
  /// The last iteration's (robustly weighted) normal matrix of the point-to-plane residuals,
  /// sum of J^T J over the pairs, J = (p x n, n) in the target frame: what the pairs fix of a
  /// small motion (rotation vector, then translation, about the target frame's origin). Divided
  /// by a residual's variance, it is the information of the pose.
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
};

class RadiusGrid;

/// Refines `initial` (target <- source) with `targetGrid` built over `target` (any cell size;
/// one near the largest phase radius is fastest). `targetNormals` must be unit normals.
IcpResult icpPointToPlane(const std::vector<Vec3f>& source, const std::vector<Vec3f>& target,
                          const std::vector<Vec3f>& targetNormals, const RadiusGrid& targetGrid,
                          const Eigen::Matrix4f& initial, const IcpOptions& options);

/// The same, building the grid itself.
IcpResult icpPointToPlane(const std::vector<Vec3f>& source, const std::vector<Vec3f>& target,
                          const std::vector<Vec3f>& targetNormals, const Eigen::Matrix4f& initial,
                          const IcpOptions& options);

}  // namespace plumb
