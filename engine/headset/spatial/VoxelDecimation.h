#pragma once
// Uniform voxel-grid decimation that keeps real samples.
//
// Each occupied voxel keeps the one input point nearest to the voxel's centroid, so every output
// point is a real sample lying on the scanned surface (a centroid would float off corners and
// edges). Returns input indices so that callers can carry any per-point attribute along.

#include <cstdint>
#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

/// Indices of the kept points, ordered by voxel (deterministic for a given input).
/// `voxelM` > 0 is the voxel edge length in metres; the grid is anchored at the origin of the
/// points' frame, so two clouds in the same frame share voxel boundaries.
std::vector<std::uint32_t> voxelDecimate(const std::vector<Vec3f>& points, float voxelM);

}  // namespace plumb
