#pragma once
// Nearest neighbours in FPFH space (33 dimensions), for scan-to-model correspondences.
//
// Exact k-d tree search degenerates to a linear scan in 33 dimensions. FPFH descriptors are
// strongly correlated (each 11-bin part sums to 100), so the index searches a projection onto
// their leading principal axes and re-ranks the few best candidates by the full 33-bin distance.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace plumb {

/// Principal axes of a descriptor sample (rows of a k x 33 matrix), for FeatureIndex.
struct FeatureProjection {
  Eigen::Matrix<float, Eigen::Dynamic, 33, Eigen::RowMajor> axes;  ///< k x 33, unit rows.
  Eigen::Matrix<float, 33, 1> mean = Eigen::Matrix<float, 33, 1>::Zero();
  int dimensions() const { return int(axes.rows()); }
};

/// Model descriptors as packs hold them: row-major N x 33 bytes (see quantizeFpfh).
using QuantizedFpfh = std::vector<std::uint8_t>;

/// The `dimensions` leading principal axes of `descriptors`, estimated from at most `sample`
/// rows spread over all of them.
FeatureProjection principalAxes(const std::vector<const QuantizedFpfh*>& descriptors,
                                int dimensions, std::size_t sample = 50000);

class FeatureIndex {
 public:
  /// The segments must outlive the index. An empty projection searches the full 33 dimensions.
  explicit FeatureIndex(const std::vector<const QuantizedFpfh*>& segments,
                        const FeatureProjection& projection = {}, int rerank = 8);
  ~FeatureIndex();
  FeatureIndex(FeatureIndex&&) noexcept;
  FeatureIndex& operator=(FeatureIndex&&) noexcept;

  struct Hit {
    std::uint32_t segment;  ///< Which array.
    std::uint32_t index;    ///< Row in that array.
    float squaredDistance;  ///< Full 33-bin distance, FPFH units.
  };
  /// A descriptor (33 floats, FPFH units) with its search key: projected once, it serves every
  /// index built with the same projection (a pack's workspaces share one).
  struct Query {
    const float* descriptor = nullptr;  ///< Must outlive the query.
    std::array<float, 33> key{};
  };
  Query prepare(const float* descriptor) const;

  /// The `k` nearest descriptors to `query`, nearest first. With a projection they are the
  /// nearest among the max(k, rerank) nearest in the projected space. `epsilon` > 0 allows an
  /// approximate tree search.
  void nearest(const Query& query, std::size_t k, float epsilon, std::vector<Hit>& out) const;
  void nearest(const float* descriptor, std::size_t k, float epsilon, std::vector<Hit>& out) const {
    nearest(prepare(descriptor), k, epsilon, out);
  }
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plumb
