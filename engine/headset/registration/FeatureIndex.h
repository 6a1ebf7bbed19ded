#pragma once
// Nearest neighbour in FPFH space (33 dimensions), for scan-to-model correspondences.

#include <cstdint>
#include <memory>
#include <vector>

namespace plumb {

class FeatureIndex {
 public:
  /// `descriptors` (row-major N x 33) must outlive the index.
  explicit FeatureIndex(const std::vector<float>& descriptors);
  ~FeatureIndex();
  FeatureIndex(FeatureIndex&&) noexcept;
  FeatureIndex& operator=(FeatureIndex&&) noexcept;

  /// Index of the descriptor nearest to `query` (33 floats), or -1 when the index is empty.
  std::int32_t nearest(const float* query) const;
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plumb
