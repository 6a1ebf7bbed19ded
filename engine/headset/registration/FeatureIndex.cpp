#include "headset/registration/FeatureIndex.h"

#include <nanoflann.hpp>

#include "headset/features/Fpfh.h"

namespace plumb {

struct FeatureIndex::Impl {
  struct Dataset {
    const std::vector<float>* data;
    std::size_t kdtree_get_point_count() const { return data->size() / kFpfhBins; }
    float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*data)[i * kFpfhBins + d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Dataset>,
                                                   Dataset, kFpfhBins, std::uint32_t>;
  Dataset dataset;
  std::unique_ptr<Tree> tree;
};

FeatureIndex::FeatureIndex(const std::vector<float>& descriptors) : impl_(std::make_unique<Impl>()) {
  impl_->dataset.data = &descriptors;
  if (!descriptors.empty()) {
    impl_->tree = std::make_unique<Impl::Tree>(kFpfhBins, impl_->dataset,
                                               nanoflann::KDTreeSingleIndexAdaptorParams(16));
    impl_->tree->buildIndex();
  }
}

FeatureIndex::~FeatureIndex() = default;
FeatureIndex::FeatureIndex(FeatureIndex&&) noexcept = default;
FeatureIndex& FeatureIndex::operator=(FeatureIndex&&) noexcept = default;

std::size_t FeatureIndex::size() const { return impl_->dataset.kdtree_get_point_count(); }

std::int32_t FeatureIndex::nearest(const float* query) const {
  if (!impl_->tree) return -1;
  std::uint32_t index = 0;
  float distance = 0;
  nanoflann::KNNResultSet<float, std::uint32_t> result(1);
  result.init(&index, &distance);
  impl_->tree->findNeighbors(result, query, nanoflann::SearchParams(32, 0.0f, false));
  return std::int32_t(index);
}

}  // namespace plumb
