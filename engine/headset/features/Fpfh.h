#pragma once
// Fast Point Feature Histograms (Rusu et al. 2009), 33 bins, computed exactly as PCL 1.13's
// FPFHEstimation does so that the two can be compared number for number:
// - SPFH of a point: the (f1, f2, f3) pair features to every neighbour within `radiusM`, binned
//   11 ways each, each increment 100 / (neighbours - 1);
// - FPFH: the neighbours' SPFH weighted by 1 / squared distance (the point itself excluded),
//   each of the three 11-bin parts normalised to sum to 100.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

constexpr int kFpfhBins = 33;

struct FpfhOptions {
  float radiusM = 0.375f;  ///< Feature radius (the pack uses 5 x voxel).
};

/// Row-major N x 33 descriptors for `points` with unit `normals`. A point with no usable
/// neighbour gets an all-zero descriptor.
std::vector<float> computeFpfh(const std::vector<Vec3f>& points, const std::vector<Vec3f>& normals,
                               const FpfhOptions& options);

/// Packs store descriptors in one byte per bin: every bin lies in [0, 100], and a step of
/// 1 / 2.55 (0.39) is far below the descriptor's own noise. byte = round(value x
/// kFpfhQuantaPerUnit).
constexpr float kFpfhQuantaPerUnit = 2.55f;
std::vector<std::uint8_t> quantizeFpfh(const std::vector<float>& descriptors);
std::vector<float> dequantizeFpfh(const std::vector<std::uint8_t>& descriptors);

}  // namespace plumb
