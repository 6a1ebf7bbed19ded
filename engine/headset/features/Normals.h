#pragma once
// Point normals by principal component analysis of each point's neighbourhood.
//
// The BIM side (pack building) and the headset side (scan) call this with the same options, as
// the method requires: both clouds are sampled, so both normals are estimated, never taken from
// the mesh.

#include <cstdint>
#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

struct NormalOptions {
  float radiusM = 0.15f;          ///< Neighbourhood radius (the pack uses 2 x voxel).
  std::size_t maxNeighbors = 30;  ///< Nearest points used within the radius.
};

struct NormalEstimate {
  std::vector<Vec3f> normals;  ///< Unit normals, oriented toward each point's viewpoint.
  /// Surface variation l0 / (l0 + l1 + l2) of the neighbourhood covariance (0 on a plane,
  /// up to 1/3 for isotropic scatter); METHOD.md section 3 keeps points with c > 0.075.
  std::vector<float> surfaceVariation;
};

/// `viewpoints` holds one sensor or probe position per point (the normal is flipped so that
/// dot(normal, viewpoint - point) >= 0). A point with fewer than three neighbours gets the unit
/// vector toward its viewpoint and a surface variation of 0.
NormalEstimate estimateNormals(const std::vector<Vec3f>& points,
                               const std::vector<Vec3f>& viewpoints, const NormalOptions& options);

}  // namespace plumb
