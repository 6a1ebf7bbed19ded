#include "desktop/deviation/PointDeviation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace plumb {
namespace {

Vec3f triangleNormal(const TriangleMesh& mesh, std::uint32_t t) {
  const Triangle& tri = mesh.triangles[t];
  const Vec3f& a = mesh.vertices[tri[0]];
  return (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a).normalized();
}

constexpr float kNearM = 0.25f;

double quantileOfSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double at = q * double(sorted.size() - 1);
  const std::size_t lo = std::size_t(at);
  const std::size_t hi = std::min(sorted.size() - 1, lo + 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - double(lo));
}

}  // namespace

std::vector<PointDeviation> pointDeviations(const RayScene& scene,
                                            const std::vector<std::uint32_t>& triangleElement,
                                            const std::vector<Vec3f>& points,
                                            const DeviationOptions& options,
                                            const Progress& progress) {
  std::vector<PointDeviation> out(points.size());
  const TriangleMesh& mesh = scene.mesh();
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (points.size() + kBlock - 1) / kBlock;
  std::atomic<std::size_t> done{0};
  progress.update("measuring deviations", 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const auto& range) {
    for (std::size_t b = range.begin(); b != range.end(); ++b) {
      if (progress.cancelled()) return;
      for (std::size_t i = b * kBlock; i < std::min(points.size(), (b + 1) * kBlock); ++i) {
        // Most points lie close to a surface: a small first radius keeps the search local, and
        // only points with nothing that near are searched again up to the limit.
        ClosestPoint c = scene.closest(points[i], std::min(options.maxDistanceM, kNearM));
        if (!c.found() && options.maxDistanceM > kNearM)
          c = scene.closest(points[i], options.maxDistanceM);
        if (!c.found()) continue;
        PointDeviation& d = out[i];
        d.triangle = c.triangle;
        d.element = c.triangle < triangleElement.size() ? triangleElement[c.triangle] : kNoElement;
        const Vec3f offset = points[i] - c.point;
        const float along = offset.dot(triangleNormal(mesh, c.triangle));
        d.signedM = along < 0 ? -c.distance : c.distance;
        d.signDefined = !c.opposedTie && (c.distance < 1e-6f ||
                                          std::fabs(along) >= options.signedCos * offset.norm());
      }
      ++done;
    }
  });
  progress.update("measuring deviations", double(done) / double(std::max<std::size_t>(1, blocks)));
  return out;
}

std::vector<ElementDeviation> elementDeviations(const std::vector<PointDeviation>& deviations,
                                                std::size_t elementCount) {
  std::vector<std::vector<double>> absolute(elementCount);
  std::vector<double> signedSum(elementCount, 0.0);
  for (const PointDeviation& d : deviations) {
    if (d.element >= elementCount) continue;
    absolute[d.element].push_back(std::fabs(double(d.signedM)));
    signedSum[d.element] += d.signedM;
  }
  std::vector<ElementDeviation> out(elementCount);
  for (std::size_t e = 0; e < elementCount; ++e) {
    std::vector<double>& a = absolute[e];
    if (a.empty()) continue;
    std::sort(a.begin(), a.end());
    ElementDeviation& s = out[e];
    s.points = a.size();
    double sum = 0;
    for (double v : a) sum += v;
    s.meanAbsM = sum / double(a.size());
    s.medianAbsM = quantileOfSorted(a, 0.5);
    s.p95AbsM = quantileOfSorted(a, 0.95);
    s.maxAbsM = a.back();
    s.biasM = signedSum[e] / double(a.size());
  }
  return out;
}

}  // namespace plumb
