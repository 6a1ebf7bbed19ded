#include "headset/registration/Icp.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

constexpr std::size_t kChunk = 1024;

struct Normal6 {
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
  double squaredError = 0;
  std::size_t pairs = 0;

  void add(const Normal6& o) {
    ata += o.ata;
    atb += o.atb;
    squaredError += o.squaredError;
    pairs += o.pairs;
  }
};

Eigen::Matrix4f smallMotion(const Eigen::Matrix<double, 6, 1>& x) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  const Eigen::Vector3d w = x.head<3>();
  const double angle = w.norm();
  if (angle > 0) {
    m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix().cast<float>();
  }
  m.topRightCorner<3, 1>() = x.tail<3>().cast<float>();
  return m;
}

/// Geman-McClure's IRLS weight of `residual` for the squared scale `s2` (1 when s2 is 0).
double robustWeight(double residual, double s2) {
  if (s2 <= 0) return 1.0;
  const double w = s2 / (s2 + residual * residual);
  return w * w;
}

}  // namespace

std::vector<IcpPhase> multiScalePhases(float baseM) {
  return {{3.0f * baseM, 30}, {3.0f * baseM, 30}, {1.2f * baseM, 30}, {0.5f * baseM, 30}};
}

IcpResult icpPointToPlane(const std::vector<Vec3f>& source, const std::vector<Vec3f>& target,
                          const std::vector<Vec3f>& targetNormals, const Eigen::Matrix4f& initial,
                          const IcpOptions& options) {
  float largest = 0.075f;
  for (const IcpPhase& phase : options.phases) largest = std::max(largest, phase.radiusM);
  const RadiusGrid grid(target, largest);
  return icpPointToPlane(source, target, targetNormals, grid, initial, options);
}

IcpResult icpPointToPlane(const std::vector<Vec3f>& source, const std::vector<Vec3f>& target,
                          const std::vector<Vec3f>& targetNormals, const RadiusGrid& grid,
                          const Eigen::Matrix4f& initial, const IcpOptions& options) {
  IcpResult result;
  result.transform = initial;
  if (source.empty() || target.empty()) return result;
  const std::vector<IcpPhase> phases =
      options.phases.empty() ? multiScalePhases(0.075f) : options.phases;
  for (const IcpPhase& phase : phases) {
    const float r2 = phase.radiusM * phase.radiusM;
    const double s2 = double(options.robustScaleM) * double(options.robustScaleM);
    for (int it = 0; it < phase.maxIterations; ++it) {
      const Eigen::Matrix3f rotation = result.transform.topLeftCorner<3, 3>();
      const Vec3f t = result.transform.topRightCorner<3, 1>();
      // Fixed chunks summed in order: the same result at any thread count.
      const std::size_t chunks = (source.size() + kChunk - 1) / kChunk;
      std::vector<Normal6> partial(chunks);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const auto& range) {
        for (std::size_t c = range.begin(); c != range.end(); ++c) {
          Normal6& acc = partial[c];
          for (std::size_t i = c * kChunk; i < std::min(source.size(), (c + 1) * kChunk); ++i) {
            const Vec3f p = rotation * source[i] + t;
            const bool facing = !options.sourceToSensor.empty();
            const Vec3f view = facing ? Vec3f(rotation * options.sourceToSensor[i]) : Vec3f::Zero();
            std::uint32_t best = 0;
            float bestD2 = r2;
            bool found = false;
            grid.forEachWithin(p, phase.radiusM, [&](std::uint32_t j, float d2) {
              if (facing && targetNormals[j].dot(view) <= 0) return;
              if (d2 < bestD2 || (d2 == bestD2 && found && j < best)) {
                bestD2 = d2;
                best = j;
                found = true;
              }
            });
            if (!found) continue;
            const Eigen::Vector3d n = targetNormals[best].cast<double>();
            const Eigen::Vector3d pd = p.cast<double>();
            const double residual = (pd - target[best].cast<double>()).dot(n);
            Eigen::Matrix<double, 6, 1> row;
            row.head<3>() = pd.cross(n);
            row.tail<3>() = n;
            const double weight = robustWeight(residual, s2);
            acc.ata.selfadjointView<Eigen::Upper>().rankUpdate(row, weight);
            acc.atb -= weight * row * residual;
            acc.squaredError += double(bestD2);
            ++acc.pairs;
          }
        }
      });
      Normal6 sum;
      for (const Normal6& part : partial) sum.add(part);
      ++result.iterations;
      result.fitness = double(sum.pairs) / double(source.size());
      result.inlierRmse = sum.pairs ? std::sqrt(sum.squaredError / double(sum.pairs)) : 0.0;
      if (sum.pairs < 6) break;
      const Eigen::Matrix<double, 6, 6> ata = sum.ata.selfadjointView<Eigen::Upper>();
      result.information = ata;
      const Eigen::Matrix<double, 6, 1> x = ata.ldlt().solve(sum.atb);
      if (!x.allFinite()) break;
      result.transform = smallMotion(x) * result.transform;
      if (x.norm() < options.convergence) break;
    }
  }
  return result;
}

}  // namespace plumb
