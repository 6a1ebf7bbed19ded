#include "headset/features/Fpfh.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "headset/common/Error.h"
#include "headset/common/WorkCount.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

constexpr int kSplit = 11;
constexpr float kPi = 3.14159265358979323846f;

/// PCL's computePairFeatures: false when the pair is degenerate.
bool pairFeatures(const Vec3f& p1, const Vec3f& n1, const Vec3f& p2, const Vec3f& n2, float& f1,
                  float& f2, float& f3) {
  Vec3f dp = p2 - p1;
  const float f4 = dp.norm();
  if (f4 == 0.0f) return false;
  Vec3f a = n1;
  Vec3f b = n2;
  const float angle1 = a.dot(dp) / f4;
  const float angle2 = b.dot(dp) / f4;
  // PCL compares acos(|angle1|) > acos(|angle2|); acos is decreasing, so compare the cosines.
  if (std::fabs(angle1) < std::fabs(angle2)) {
    std::swap(a, b);
    dp = -dp;
    f3 = -angle2;
  } else {
    f3 = angle1;
  }
  Vec3f v = dp.cross(a);
  const float vNorm = v.norm();
  if (vNorm == 0.0f) return false;
  v /= vNorm;
  const Vec3f w = a.cross(v);
  f2 = v.dot(b);
  f1 = std::atan2(w.dot(b), a.dot(b));
  return true;
}

inline int binOf(float unit) {
  const int bin = int(std::floor(float(kSplit) * unit));
  return bin < 0 ? 0 : (bin >= kSplit ? kSplit - 1 : bin);
}

}  // namespace

std::vector<float> computeFpfh(const std::vector<Vec3f>& points, const std::vector<Vec3f>& normals,
                               const FpfhOptions& options) {
  if (normals.size() != points.size()) {
    throw Error(ErrorCode::InvalidArgument, {}, "FPFH needs one normal per point");
  }
  countWork(Work::DescribedPoints, points.size());
  const std::size_t n = points.size();
  std::vector<float> spfh(n * kFpfhBins, 0.0f);
  std::vector<float> fpfh(n * kFpfhBins, 0.0f);
  if (n == 0) return fpfh;
  const RadiusGrid grid(points, options.radiusM);
  const float radius = options.radiusM;
  // Each neighbourhood is searched once and kept for the weighting pass (8 bytes a neighbour).
  std::vector<std::vector<Neighbor>> neighborhoods(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      std::vector<Neighbor>& neighbors = neighborhoods[i];
      neighbors.clear();
      grid.forEachWithin(points[i], radius, [&](std::uint32_t j, float d2) {
        neighbors.push_back({j, d2});
      });
      if (neighbors.size() < 2) continue;
      const float increment = 100.0f / float(neighbors.size() - 1);
      float* hist = &spfh[i * kFpfhBins];
      for (const Neighbor& nb : neighbors) {
        if (nb.index == i) continue;
        float f1, f2, f3;
        if (!pairFeatures(points[i], normals[i], points[nb.index], normals[nb.index], f1, f2, f3))
          continue;
        hist[binOf((f1 + kPi) / (2.0f * kPi))] += increment;
        hist[kSplit + binOf((f2 + 1.0f) * 0.5f)] += increment;
        hist[2 * kSplit + binOf((f3 + 1.0f) * 0.5f)] += increment;
      }
    }
  });

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
    std::array<double, kFpfhBins> acc;
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      std::vector<Neighbor> neighbors = std::move(neighborhoods[i]);
      acc.fill(0.0);
      for (const Neighbor& nb : neighbors) {
        if (nb.squaredDistance == 0.0f) continue;
        const double weight = 1.0 / double(nb.squaredDistance);
        const float* h = &spfh[std::size_t(nb.index) * kFpfhBins];
        for (int b = 0; b < kFpfhBins; ++b) acc[b] += double(h[b]) * weight;
      }
      float* out = &fpfh[i * kFpfhBins];
      for (int part = 0; part < 3; ++part) {
        double sum = 0.0;
        for (int b = 0; b < kSplit; ++b) sum += acc[part * kSplit + b];
        if (sum == 0.0) continue;
        const double scale = 100.0 / sum;
        for (int b = 0; b < kSplit; ++b)
          out[part * kSplit + b] = float(acc[part * kSplit + b] * scale);
      }
    }
  });
  return fpfh;
}

std::vector<std::uint8_t> quantizeFpfh(const std::vector<float>& descriptors) {
  std::vector<std::uint8_t> out(descriptors.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] =
        std::uint8_t(std::lround(std::clamp(descriptors[i] * kFpfhQuantaPerUnit, 0.0f, 255.0f)));
  return out;
}

std::vector<float> dequantizeFpfh(const std::vector<std::uint8_t>& descriptors) {
  std::vector<float> out(descriptors.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(descriptors[i]) / kFpfhQuantaPerUnit;
  return out;
}

}  // namespace plumb
