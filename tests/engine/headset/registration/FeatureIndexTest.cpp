// The FPFH index over pack (byte) descriptors: exact in 33 dimensions without a projection; with
// the principal-axes projection and re-ranking it finds the exact nearest descriptor for nearly
// every query of real FPFH descriptors.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "headset/features/Fpfh.h"
#include "headset/features/Normals.h"
#include "headset/registration/FeatureIndex.h"

namespace plumb {
namespace {

/// FPFH of points on the inside of a box room with a few boxes in it.
std::vector<float> roomDescriptors(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Vec3f> points, viewpoints;
  const auto face = [&](Vec3f o, Vec3f a, Vec3f b, int n) {
    for (int k = 0; k < n; ++k) {
      points.push_back(o + u(rng) * a + u(rng) * b);
      viewpoints.emplace_back(2.5f, 2, 1.5f);
    }
  };
  face({0, 0, 0}, {5, 0, 0}, {0, 4, 0}, 1500);
  face({0, 0, 0}, {5, 0, 0}, {0, 0, 2.7f}, 800);
  face({0, 0, 0}, {0, 4, 0}, {0, 0, 2.7f}, 700);
  face({1, 1, 0}, {0.6f, 0, 0}, {0, 0, 0.8f}, 200);
  face({1, 1, 0.8f}, {0.6f, 0, 0}, {0, 0.6f, 0}, 200);
  face({3, 2.5f, 0}, {0, 0.5f, 0}, {0, 0, 1.2f}, 200);
  NormalOptions normals;
  normals.radiusM = 0.3f;
  const NormalEstimate n = estimateNormals(points, viewpoints, normals);
  return computeFpfh(points, n.normals, FpfhOptions{0.75f});
}

/// The smallest squared distance from `q` to a row of `data` (flat walls give many equal
/// descriptors, so the nearest row is not unique; its distance is).
float bruteNearest(const std::vector<float>& data, const float* q) {
  float bestD = 1e30f;
  for (std::size_t r = 0; r < data.size() / kFpfhBins; ++r) {
    float d = 0;
    for (int b = 0; b < kFpfhBins; ++b)
      d += (data[r * kFpfhBins + b] - q[b]) * (data[r * kFpfhBins + b] - q[b]);
    bestD = std::min(bestD, d);
  }
  return bestD;
}

TEST(FeatureIndex, ExactWithoutProjectionNearlyExactWithIt) {
  // The model side as a pack stores it (one byte per bin), the queries as a scan computes them.
  const QuantizedFpfh model = quantizeFpfh(roomDescriptors(1));
  const std::vector<float> modelValues = dequantizeFpfh(model), queries = roomDescriptors(2);
  const FeatureIndex exact({&model});
  // 8 axes (the registration default, searched by a tree of fixed dimension) and 10.
  const FeatureIndex projected8({&model}, principalAxes({&model}, 8), 8);
  const FeatureIndex projected10({&model}, principalAxes({&model}, 10), 8);
  std::vector<FeatureIndex::Hit> hits;
  int exactAgree = 0, agree8 = 0, agree10 = 0, n = 0;
  for (std::size_t r = 0; r < queries.size() / kFpfhBins; r += 7, ++n) {
    const float* q = &queries[r * kFpfhBins];
    const float truth = bruteNearest(modelValues, q);
    const auto same = [&](const FeatureIndex& index) {
      index.nearest(q, 1, 0.0f, hits);
      return hits.at(0).squaredDistance <= truth * 1.0001f + 1e-6f ? 1 : 0;
    };
    exactAgree += same(exact);
    agree8 += same(projected8);
    agree10 += same(projected10);
  }
  std::printf("exact %d / %d, projected on 8 axes %d, on 10 axes %d\n", exactAgree, n, agree8,
              agree10);
  EXPECT_EQ(exactAgree, n);
  EXPECT_GE(agree8, int(0.9 * n));
  EXPECT_GE(agree10, int(0.9 * n));
}

}  // namespace
}  // namespace plumb
