#pragma once
// Nearest neighbours in FPFH space (33 dimensions), for scan-to-model correspondences. One
// index can span many descriptor arrays (every workspace of a pack), so that one search per scan
// point serves every room at once.

#include <cstdint>
#include <memory>
#include <vector>

namespace plumb {

class FeatureIndex {
 public:
  /// Each segment is a row-major N x 33 array; the arrays must outlive the index.
  explicit FeatureIndex(const std::vector<const std::vector<float>*>& segments);
  ~FeatureIndex();
  FeatureIndex(FeatureIndex&&) noexcept;
  FeatureIndex& operator=(FeatureIndex&&) noexcept;

  struct Hit {
    std::uint32_t segment;  ///< Which array.
    std::uint32_t index;    ///< Row in that array.
    float squaredDistance;
  };
  /// The `k` nearest descriptors over every segment, nearest first. `epsilon` > 0 allows an
  /// approximate search (a hit may be up to 1 + epsilon times farther than the true one).
  void nearest(const float* query, std::size_t k, float epsilon, std::vector<Hit>& out) const;
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plumb
