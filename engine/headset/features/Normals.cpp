#include "headset/features/Normals.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Eigenvalues>

#include "headset/common/Error.h"
#include "headset/common/WorkCount.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {

NormalEstimate estimateNormals(const std::vector<Vec3f>& points,
                               const std::vector<Vec3f>& viewpoints, const NormalOptions& options) {
  if (viewpoints.size() != points.size()) {
    throw Error(ErrorCode::InvalidArgument, {}, "one viewpoint per point is required");
  }
  countWork(Work::DescribedPoints, points.size());
  const std::size_t n = points.size();
  NormalEstimate out;
  out.normals.resize(n);
  out.surfaceVariation.resize(n);
  if (n == 0) return out;
  const RadiusGrid grid(points, options.radiusM);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
    std::vector<Neighbor> neighbors;
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Vec3f toView = viewpoints[i] - points[i];
      grid.search(points[i], options.radiusM, options.maxNeighbors, neighbors);
      if (neighbors.size() < 3) {
        const float len = toView.norm();
        out.normals[i] = len > 0 ? Vec3f(toView / len) : Vec3f::UnitZ();
        out.surfaceVariation[i] = 0.0f;
        continue;
      }
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const Neighbor& nb : neighbors) mean += points[nb.index].cast<double>();
      mean /= double(neighbors.size());
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const Neighbor& nb : neighbors) {
        const Eigen::Vector3d d = points[nb.index].cast<double>() - mean;
        cov.noalias() += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
      solver.computeDirect(cov);
      const Eigen::Vector3d values = solver.eigenvalues().cwiseMax(0.0);
      Vec3f normal = solver.eigenvectors().col(0).cast<float>().normalized();
      if (normal.dot(toView) < 0.0f) normal = -normal;
      out.normals[i] = normal;
      const double sum = values.sum();
      out.surfaceVariation[i] = sum > 0 ? float(values[0] / sum) : 0.0f;
    }
  });
  return out;
}

}  // namespace plumb
