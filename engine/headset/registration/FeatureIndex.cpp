#include "headset/registration/FeatureIndex.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "headset/common/WorkCount.h"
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
    // nanoflann's dataset and metric interfaces name the next four.
    // NOLINTNEXTLINE(readability-identifier-naming)
    std::size_t kdtree_get_point_count() const { return segmentStart.back(); }
    /// In the units the tree searches: projection steps, or descriptor bytes.
    // NOLINTNEXTLINE(readability-identifier-naming)
    float kdtree_get_pt(std::size_t i, std::size_t d) const {
      return projected.empty() ? float(row(i)[d]) : float(projected[i * std::size_t(dims) + d]);
    }
    template <class Box>
    // NOLINTNEXTLINE(readability-identifier-naming)
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  /// Squared distance to a stored row, read once per row rather than per coordinate.
  struct Metric {
    using ElementType = float;
    using DistanceType = float;
    const Dataset& data;
    explicit Metric(const Dataset& d) : data(d) {}
    float evalMetric(const float* a, std::uint32_t row, std::size_t size) const {
      return data.projected.empty()
                 ? squaredTo(a, data.row(row), size)
                 : squaredTo(a, &data.projected[std::size_t(row) * std::size_t(data.dims)], size);
    }
    template <class Stored>
    static float squaredTo(const float* a, const Stored* r, std::size_t size) {
      float sum = 0;
      for (std::size_t d = 0; d < size; ++d) sum += (a[d] - float(r[d])) * (a[d] - float(r[d]));
      return sum;
    }
    template <typename U, typename V>
    // NOLINTNEXTLINE(readability-identifier-naming)
    float accum_dist(const U a, const V b, std::size_t) const {
      return (a - b) * (a - b);
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<Metric, Dataset, -1, std::uint32_t>;
  /// The default projection's tree, its dimension fixed at compile time (loops unrolled).
  static constexpr int kFixedDims = 8;
  using FixedTree = nanoflann::KDTreeSingleIndexAdaptor<Metric, Dataset, kFixedDims, std::uint32_t>;
  Dataset dataset;
  FeatureProjection projection;
  int rerank = 8;
  std::unique_ptr<Tree> tree;  ///< One of the two, for the other dimensions.
  std::unique_ptr<FixedTree> fixedTree;

  bool empty() const { return !tree && !fixedTree; }
  template <class Result>
  void find(Result& result, const float* key, const nanoflann::SearchParams& params) const {
    if (fixedTree)
      fixedTree->findNeighbors(result, key, params);
    else
      tree->findNeighbors(result, key, params);
  }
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
    const nanoflann::KDTreeSingleIndexAdaptorParams leaves(16);
    if (data.dims == Impl::kFixedDims) {
      impl_->fixedTree = std::make_unique<Impl::FixedTree>(data.dims, data, leaves);
      impl_->fixedTree->buildIndex();
    } else {
      impl_->tree = std::make_unique<Impl::Tree>(data.dims, data, leaves);
      impl_->tree->buildIndex();
    }
  }
}

FeatureIndex::~FeatureIndex() = default;
FeatureIndex::FeatureIndex(FeatureIndex&&) noexcept = default;
FeatureIndex& FeatureIndex::operator=(FeatureIndex&&) noexcept = default;

std::size_t FeatureIndex::size() const {
  return impl_->dataset.segmentStart.back();
}

FeatureIndex::Query FeatureIndex::prepare(const float* descriptor) const {
  Query q;
  q.descriptor = descriptor;
  const Eigen::Map<const Eigen::Matrix<float, 33, 1>> x(descriptor);
  const int dims = impl_->projection.dimensions();
  if (dims > 0) {
    const Eigen::Matrix<float, 33, 1> centred = x - impl_->projection.mean;
    for (int d = 0; d < dims; ++d)
      q.key[std::size_t(d)] = impl_->projection.axes.row(d).dot(centred) * Impl::kProjectedSteps;
  } else {
    for (int b = 0; b < kFpfhBins; ++b) q.key[std::size_t(b)] = x[b] * kFpfhQuantaPerUnit;
  }
  return q;
}

void FeatureIndex::nearest(const Query& query, std::size_t k, float epsilon,
                           std::vector<Hit>& out) const {
  out.clear();
  if (impl_->empty() || k == 0) return;
  countWork(Work::FeatureQueries, 1);
  const bool projecting = !impl_->dataset.projected.empty();
  const std::size_t searched =
      std::min(size(), projecting ? std::max(k, std::size_t(impl_->rerank)) : k);
  constexpr std::size_t kOnStack = 64;
  std::uint32_t rowsOnStack[kOnStack];
  float distancesOnStack[kOnStack];
  std::vector<std::uint32_t> rowsOnHeap;
  std::vector<float> distancesOnHeap;
  std::uint32_t* rows = rowsOnStack;
  float* distances = distancesOnStack;
  if (searched > kOnStack) {
    rowsOnHeap.resize(searched);
    distancesOnHeap.resize(searched);
    rows = rowsOnHeap.data();
    distances = distancesOnHeap.data();
  }
  nanoflann::KNNResultSet<float, std::uint32_t> result(searched);
  result.init(rows, distances);
  impl_->find(result, query.key.data(), nanoflann::SearchParams(32, epsilon, true));
  const std::size_t found = result.size();
  float scaledQuery[kFpfhBins];
  for (int b = 0; b < kFpfhBins; ++b) scaledQuery[b] = query.descriptor[b] * kFpfhQuantaPerUnit;
  const Impl::Dataset& data = impl_->dataset;
  for (std::size_t h = 0; h < found; ++h) {
    const std::uint32_t row = rows[h];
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
