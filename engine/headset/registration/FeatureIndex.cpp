#include "headset/registration/FeatureIndex.h"

#include <nanoflann.hpp>

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "headset/features/Fpfh.h"

namespace plumb {

FeatureProjection principalAxes(const std::vector<const std::vector<float>*>& descriptors,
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
      const Eigen::Matrix<double, 33, 1> x =
          Eigen::Map<const Eigen::Matrix<float, 33, 1>>(d->data() + r).cast<double>();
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
  struct Dataset {
    std::vector<const float*> rows;  ///< Global row -> its 33 floats.
    std::vector<float> projected;    ///< Global row -> its projection (when projecting).
    int dims = kFpfhBins;
    std::size_t kdtree_get_point_count() const { return rows.size(); }
    float kdtree_get_pt(std::size_t i, std::size_t d) const {
      return projected.empty() ? rows[i][d] : projected[i * std::size_t(dims) + d];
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
  std::vector<std::uint32_t> segmentStart;  ///< First global row of each segment, plus the end.
  std::unique_ptr<Tree> tree;
};

FeatureIndex::FeatureIndex(const std::vector<const std::vector<float>*>& segments,
                           const FeatureProjection& projection, int rerank)
    : impl_(std::make_unique<Impl>()) {
  impl_->projection = projection;
  impl_->rerank = std::max(1, rerank);
  for (const std::vector<float>* s : segments) {
    impl_->segmentStart.push_back(std::uint32_t(impl_->dataset.rows.size()));
    for (std::size_t r = 0; r + kFpfhBins <= s->size(); r += kFpfhBins)
      impl_->dataset.rows.push_back(s->data() + r);
  }
  impl_->segmentStart.push_back(std::uint32_t(impl_->dataset.rows.size()));
  const int dims = projection.dimensions();
  if (dims > 0) {
    impl_->dataset.dims = dims;
    impl_->dataset.projected.resize(impl_->dataset.rows.size() * std::size_t(dims));
    for (std::size_t i = 0; i < impl_->dataset.rows.size(); ++i) {
      const Eigen::Matrix<float, 33, 1> x =
          Eigen::Map<const Eigen::Matrix<float, 33, 1>>(impl_->dataset.rows[i]);
      Eigen::Map<Eigen::VectorXf>(impl_->dataset.projected.data() + i * std::size_t(dims), dims) =
          projection.axes * (x - projection.mean);
    }
  }
  if (!impl_->dataset.rows.empty()) {
    impl_->tree = std::make_unique<Impl::Tree>(impl_->dataset.dims, impl_->dataset,
                                               nanoflann::KDTreeSingleIndexAdaptorParams(16));
    impl_->tree->buildIndex();
  }
}

FeatureIndex::~FeatureIndex() = default;
FeatureIndex::FeatureIndex(FeatureIndex&&) noexcept = default;
FeatureIndex& FeatureIndex::operator=(FeatureIndex&&) noexcept = default;

std::size_t FeatureIndex::size() const {
  return impl_->dataset.rows.size();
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
  const std::vector<std::uint32_t>& start = impl_->segmentStart;
  for (std::uint32_t row : rows) {
    float d2 = 0;
    const float* r = impl_->dataset.rows[row];
    for (int b = 0; b < kFpfhBins; ++b) d2 += (r[b] - query[b]) * (r[b] - query[b]);
    const auto segment =
        std::uint32_t(std::upper_bound(start.begin(), start.end(), row) - start.begin() - 1);
    out.push_back({segment, row - start[segment], d2});
  }
  std::stable_sort(out.begin(), out.end(), [](const Hit& a, const Hit& b) {
    return a.squaredDistance < b.squaredDistance;
  });
  if (out.size() > k) out.resize(k);
}

}  // namespace plumb
