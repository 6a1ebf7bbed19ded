#include "headset/registration/FeatureIndex.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "headset/features/Fpfh.h"

namespace plumb {

namespace {

/// A stored row in FPFH units.
Eigen::Matrix<float, 33, 1> rowValues(const std::uint8_t* row) {
  return Eigen::Map<const Eigen::Matrix<std::uint8_t, 33, 1>>(row).cast<float>() /
         kFpfhQuantaPerUnit;
}

}  // namespace

FeatureProjection principalAxes(const std::vector<const QuantizedFpfh*>& descriptors,
                                int dimensions, std::size_t sample) {
  std::size_t total = 0;
  for (const auto* d : descriptors) total += d->size() / kFpfhBins;
  FeatureProjection out;
  if (total == 0 || dimensions <= 0) return out;
  const std::size_t stride = std::max<std::size_t>(1, total / std::max<std::size_t>(1, sample));
  Eigen::Matrix<double, 33, 1> sum = Eigen::Matrix<double, 33, 1>::Zero();
  Eigen::Matrix<double, 33, 33> outer = Eigen::Matrix<double, 33, 33>::Zero();
  std::size_t n = 0, row = 0;
  for (const auto* d : descriptors) {
    for (std::size_t r = 0; r + kFpfhBins <= d->size(); r += kFpfhBins, ++row) {
      if (row % stride != 0) continue;
      const Eigen::Matrix<double, 33, 1> x = rowValues(d->data() + r).cast<double>();
      sum += x;
      outer += x * x.transpose();
      ++n;
    }
  }
  const Eigen::Matrix<double, 33, 1> mean = sum / double(n);
  const Eigen::Matrix<double, 33, 33> covariance = outer / double(n) - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 33, 33>> eigen(covariance);
  const int k = std::min(dimensions, 33);
  out.axes.resize(k, 33);
  for (int i = 0; i < k; ++i)
    out.axes.row(i) = eigen.eigenvectors().col(32 - i).transpose().cast<float>();
  out.mean = mean.cast<float>();
  return out;
}

struct FeatureIndex::Impl {
  /// Projected coordinates are held in 16 bits, in steps of 1 / kProjectedSteps FPFH units
  /// (descriptors span at most a few hundred units; the bytes they come from step by 0.39).
  static constexpr float kProjectedSteps = 64.0f;

  struct Dataset {
    std::vector<const std::uint8_t*> segmentRows;  ///< First row of each segment.
    std::vector<std::uint32_t> segmentStart;  ///< First global row of each segment, plus the end.
    std::vector<std::int16_t> projected;      ///< Global row -> its projection (when projecting).
    int dims = kFpfhBins;

    std::uint32_t segmentOf(std::size_t row) const {
      if (segmentRows.size() == 1) return 0;
      return std::uint32_t(std::upper_bound(segmentStart.begin(), segmentStart.end(), row) -
                           segmentStart.begin() - 1);
    }
    const std::uint8_t* row(std::size_t i) const {
      const std::uint32_t s = segmentOf(i);
      return segmentRows[s] + (i - segmentStart[s]) * kFpfhBins;
    }
    std::size_t kdtree_get_point_count() const { return segmentStart.back(); }
    float kdtree_get_pt(std::size_t i, std::size_t d) const {
      return projected.empty() ? float(row(i)[d]) / kFpfhQuantaPerUnit
                               : float(projected[i * std::size_t(dims) + d]) / kProjectedSteps;
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Dataset>,
                                                   Dataset, -1, std::uint32_t>;
  Dataset dataset;
  FeatureProjection projection;
  int rerank = 8;
  std::unique_ptr<Tree> tree;
};

FeatureIndex::FeatureIndex(const std::vector<const QuantizedFpfh*>& segments,
                           const FeatureProjection& projection, int rerank)
    : impl_(std::make_unique<Impl>()) {
  impl_->projection = projection;
  impl_->rerank = std::max(1, rerank);
  Impl::Dataset& data = impl_->dataset;
  std::uint32_t rows = 0;
  for (const QuantizedFpfh* s : segments) {
    data.segmentRows.push_back(s->data());
    data.segmentStart.push_back(rows);
    rows += std::uint32_t(s->size() / kFpfhBins);
  }
  data.segmentStart.push_back(rows);
  const int dims = projection.dimensions();
  if (dims > 0) {
    data.dims = dims;
    data.projected.resize(std::size_t(rows) * std::size_t(dims));
    for (std::size_t i = 0; i < rows; ++i) {
      const Eigen::VectorXf p = projection.axes * (rowValues(data.row(i)) - projection.mean);
      for (int d = 0; d < dims; ++d) {
        data.projected[i * std::size_t(dims) + std::size_t(d)] = std::int16_t(
            std::lround(std::clamp(p[d] * Impl::kProjectedSteps, -32767.0f, 32767.0f)));
      }
    }
  }
  if (rows > 0) {
    impl_->tree = std::make_unique<Impl::Tree>(data.dims, data,
                                               nanoflann::KDTreeSingleIndexAdaptorParams(16));
    impl_->tree->buildIndex();
  }
}

FeatureIndex::~FeatureIndex() = default;
FeatureIndex::FeatureIndex(FeatureIndex&&) noexcept = default;
FeatureIndex& FeatureIndex::operator=(FeatureIndex&&) noexcept = default;

std::size_t FeatureIndex::size() const {
  return impl_->dataset.segmentStart.back();
}

void FeatureIndex::nearest(const float* query, std::size_t k, float epsilon,
                           std::vector<Hit>& out) const {
  out.clear();
  if (!impl_->tree || k == 0) return;
  const bool projecting = !impl_->dataset.projected.empty();
  const std::size_t searched =
      std::min(size(), projecting ? std::max(k, std::size_t(impl_->rerank)) : k);
  std::vector<std::uint32_t> rows(searched);
  std::vector<float> distances(searched);
  nanoflann::KNNResultSet<float, std::uint32_t> result(searched);
  result.init(rows.data(), distances.data());
  Eigen::VectorXf projected;
  const float* key = query;
  if (projecting) {
    const Eigen::Matrix<float, 33, 1> x = Eigen::Map<const Eigen::Matrix<float, 33, 1>>(query);
    projected = impl_->projection.axes * (x - impl_->projection.mean);
    key = projected.data();
  }
  impl_->tree->findNeighbors(result, key, nanoflann::SearchParams(32, epsilon, true));
  rows.resize(result.size());
  float scaledQuery[kFpfhBins];
  for (int b = 0; b < kFpfhBins; ++b) scaledQuery[b] = query[b] * kFpfhQuantaPerUnit;
  const Impl::Dataset& data = impl_->dataset;
  for (std::uint32_t row : rows) {
    float d2 = 0;
    const std::uint8_t* r = data.row(row);
    for (int b = 0; b < kFpfhBins; ++b) {
      const float d = float(r[b]) - scaledQuery[b];
      d2 += d * d;
    }
    d2 /= kFpfhQuantaPerUnit * kFpfhQuantaPerUnit;
    const std::uint32_t segment = data.segmentOf(row);
    out.push_back({segment, row - data.segmentStart[segment], d2});
  }
  std::stable_sort(out.begin(), out.end(), [](const Hit& a, const Hit& b) {
    return a.squaredDistance < b.squaredDistance;
  });
  if (out.size() > k) out.resize(k);
}

}  // namespace plumb
