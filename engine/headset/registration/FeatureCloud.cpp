#include "headset/registration/FeatureCloud.h"

#include "headset/features/Fpfh.h"
#include "headset/features/Normals.h"
#include "headset/spatial/VoxelDecimation.h"

namespace plumb {

FeatureCloud buildFeatureCloud(const std::vector<Vec3f>& points,
                               const std::vector<Vec3f>& viewpoints, float voxelM,
                               const PackParameters& parameters, CloudContent content) {
  FeatureCloud out;
  out.voxelM = voxelM;
  const std::vector<std::uint32_t> kept = voxelDecimate(points, voxelM);
  std::vector<Vec3f> keptViewpoints;
  out.points.reserve(kept.size());
  keptViewpoints.reserve(kept.size());
  for (std::uint32_t k : kept) {
    out.points.push_back(points[k]);
    keptViewpoints.push_back(viewpoints[k]);
  }
  if (content == CloudContent::Points) return out;
  NormalOptions normals;
  normals.radiusM = float(parameters.normalRadiusFactor) * voxelM;
  normals.maxNeighbors = std::size_t(parameters.normalMaxNeighbors);
  NormalEstimate estimate = estimateNormals(out.points, keptViewpoints, normals);
  out.normals = std::move(estimate.normals);
  out.surfaceVariation = std::move(estimate.surfaceVariation);
  if (content == CloudContent::NormalsAndFpfh) {
    out.fpfh = computeFpfh(out.points, out.normals,
                           FpfhOptions{float(parameters.fpfhRadiusFactor) * voxelM});
  }
  return out;
}

}  // namespace plumb
