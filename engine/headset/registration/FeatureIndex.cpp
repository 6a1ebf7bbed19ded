#include "headset/registration/FeatureIndex.h"

#include <nanoflann.hpp>

#include <algorithm>

#include "headset/features/Fpfh.h"

namespace plumb {

struct FeatureIndex::Impl {
  struct Dataset {
    std::vector<const float*> rows;  ///< Global row -> its 33 floats.
    std::size_t kdtree_get_point_count() const { return rows.size(); }
    float kdtree_get_pt(std::size_t i, std::size_t d) const { return rows[i][d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Dataset>,
                                                   Dataset, kFpfhBins, std::uint32_t>;
  Dataset dataset;
  std::vector<std::uint32_t> segmentStart;  ///< First global row of each segment, plus the end.
  std::unique_ptr<Tree> tree;
};

FeatureIndex::FeatureIndex(const std::vector<const std::vector<float>*>& segments)
    : impl_(std::make_unique<Impl>()) {
  for (const std::vector<float>* s : segments) {
    impl_->segmentStart.push_back(std::uint32_t(impl_->dataset.rows.size()));
    for (std::size_t r = 0; r + kFpfhBins <= s->size(); r += kFpfhBins)
      impl_->dataset.rows.push_back(s->data() + r);
  }
  impl_->segmentStart.push_back(std::uint32_t(impl_->dataset.rows.size()));
  if (!impl_->dataset.rows.empty()) {
    impl_->tree = std::make_unique<Impl::Tree>(kFpfhBins, impl_->dataset,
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
  k = std::min(k, size());
  std::vector<std::uint32_t> rows(k);
  std::vector<float> distances(k);
  nanoflann::KNNResultSet<float, std::uint32_t> result(k);
  result.init(rows.data(), distances.data());
  impl_->tree->findNeighbors(result, query, nanoflann::SearchParams(32, epsilon, true));
  const std::vector<std::uint32_t>& start = impl_->segmentStart;
  for (std::size_t h = 0; h < result.size(); ++h) {
    const auto segment =
        std::uint32_t(std::upper_bound(start.begin(), start.end(), rows[h]) - start.begin() - 1);
    out.push_back({segment, rows[h] - start[segment], distances[h]});
  }
}

}  // namespace plumb
