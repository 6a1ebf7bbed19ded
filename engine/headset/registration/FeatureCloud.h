#pragma once
// A cloud ready for registration at one resolution: points, normals and FPFH computed with a
// pack's parameters, so that scan and model descriptors are comparable.

#include <cstdint>
#include <vector>

#include "headset/geometry/PointCloud.h"
#include "headset/pack/Pack.h"

namespace plumb {

struct FeatureCloud {
  float voxelM = 0;
  std::vector<Vec3f> points;
  std::vector<Vec3f> normals;
  std::vector<float> fpfh;              ///< Row-major N x 33; empty when not computed.
  std::vector<float> surfaceVariation;  ///< Per point (scan side only).
};

/// What buildFeatureCloud computes beyond the decimated points.
enum class CloudContent { Points, Normals, NormalsAndFpfh };

/// Decimates `points` (with one viewpoint each: the sensor position that saw it) on a voxel
/// grid of `voxelM`; then, as `content` asks, estimates normals (and surface variation)
/// oriented toward the viewpoints with the pack's normal parameters, and FPFH with the pack's
/// FPFH radius factor.
FeatureCloud buildFeatureCloud(const std::vector<Vec3f>& points,
                               const std::vector<Vec3f>& viewpoints, float voxelM,
                               const PackParameters& parameters, CloudContent content);

}  // namespace plumb
