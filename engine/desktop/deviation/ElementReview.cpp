#include "desktop/deviation/ElementReview.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "headset/common/Error.h"

namespace plumb {

const char* elementStatusName(ElementStatus status) {
  switch (status) {
    case ElementStatus::Within:
      return "within";
    case ElementStatus::OutOfTolerance:
      return "out of tolerance";
    case ElementStatus::NotObserved:
      return "not observed";
    case ElementStatus::Missing:
      return "missing";
    case ElementStatus::Uncertain:
      return "uncertain";
  }
  return "not observed";
}

namespace {

enum class Sight : std::uint8_t { None, Seen, Through, Short };

struct SightLine {
  std::uint32_t element = kNoElement;
  Sight sight = Sight::None;
};

/// Connected groups of `points` over a voxel grid (26-neighbourhood), largest first.
std::vector<UnexpectedCluster> clusterPoints(const std::vector<Vec3f>& points,
                                             const ClusterOptions& options) {
  using Key = std::array<int, 3>;
  std::map<Key, std::vector<std::uint32_t>> voxels;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const Vec3f v = points[i] / options.voxelM;
    voxels[{int(std::floor(v.x())), int(std::floor(v.y())), int(std::floor(v.z()))}].push_back(i);
  }
  std::map<Key, int> label;
  std::vector<UnexpectedCluster> out;
  for (const auto& entry : voxels) {
    const Key& seed = entry.first;
    if (label.count(seed)) continue;
    const int id = int(out.size());
    out.emplace_back();
    UnexpectedCluster& c = out.back();
    c.boundsMin = Vec3f::Constant(1e30f);
    c.boundsMax = Vec3f::Constant(-1e30f);
    std::vector<Key> stack{seed};
    label[seed] = id;
    while (!stack.empty()) {
      const Key k = stack.back();
      stack.pop_back();
      for (std::uint32_t i : voxels.at(k)) {
        c.centroid += points[i];
        c.boundsMin = c.boundsMin.cwiseMin(points[i]);
        c.boundsMax = c.boundsMax.cwiseMax(points[i]);
        ++c.points;
      }
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const Key n = {k[0] + dx, k[1] + dy, k[2] + dz};
            if (voxels.count(n) && !label.count(n)) {
              label[n] = id;
              stack.push_back(n);
            }
          }
    }
    c.centroid /= float(c.points);
  }
  out.erase(
      std::remove_if(out.begin(), out.end(),
                     [&](const UnexpectedCluster& c) { return c.points < options.minPoints; }),
      out.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.points > b.points; });
  return out;
}

}  // namespace

CaptureReview reviewCapture(const Model& model, const RayScene& scene,
                            const std::vector<Vec3f>& points, const std::vector<Vec3f>& viewpoints,
                            const ReviewOptions& options, const ClusterOptions& clusterOptions,
                            const Progress& progress) {
  if (points.size() != viewpoints.size())
    throw Error(ErrorCode::InvalidArgument, {}, "one viewpoint per point is needed");
  const std::size_t elementCount = model.elements.size();
  progress.update("checking sight lines", 0.0);
  std::vector<SightLine> lines(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 2048), [&](const auto& r) {
    if (progress.cancelled()) return;
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3f line = points[i] - viewpoints[i];
      const float range = line.norm();
      if (range <= 0) continue;
      const Vec3f direction = line / range;
      const RayHit hit = scene.intersect(viewpoints[i], direction, range + 1.0f);
      if (!hit.hit() || hit.triangle >= model.triangleElement.size()) continue;
      SightLine& s = lines[i];
      s.element = model.triangleElement[hit.triangle];
      if (range > hit.distance + options.throughM)
        s.sight = Sight::Through;
      else if (std::fabs(range - hit.distance) <= options.bandM)
        s.sight = Sight::Seen;
      else
        s.sight = Sight::Short;  // something stood in front of it (clutter)
    }
  });
  scene.countRays(points.size());
  DeviationOptions nearest;
  nearest.maxDistanceM = options.bandM;
  const std::vector<PointDeviation> deviations =
      pointDeviations(scene, model.triangleElement, points, nearest, progress);

  CaptureReview review;
  std::vector<ElementReview>& out = review.elements;
  out.resize(elementCount);
  for (const SightLine& s : lines) {
    if (s.element >= elementCount) continue;
    ElementReview& e = out[s.element];
    ++e.expectedRays;
    e.seenRays += s.sight == Sight::Seen ? 1 : 0;
    e.throughRays += s.sight == Sight::Through ? 1 : 0;
  }
  const std::vector<ElementDeviation> figures = elementDeviations(deviations, elementCount);
  std::vector<std::vector<float>> signedByElement(elementCount);
  for (const PointDeviation& d : deviations)
    if (d.element < elementCount) signedByElement[d.element].push_back(d.signedM);
  for (std::size_t k = 0; k < elementCount; ++k) {
    ElementReview& e = out[k];
    e.figures = figures[k];
    std::vector<float>& v = signedByElement[k];
    if (!v.empty()) {
      std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
      e.medianSignedM = v[v.size() / 2];
    }
    const auto tolerance = options.toleranceByType.find(model.elements[k].type);
    e.toleranceM =
        tolerance == options.toleranceByType.end() ? options.defaultToleranceM : tolerance->second;
    e.observedShare = e.expectedRays ? double(e.seenRays) / double(e.expectedRays) : 0.0;
    if (e.expectedRays < options.minRays) {
      e.status = ElementStatus::NotObserved;
    } else if (double(e.throughRays) >= options.missingShare * double(e.expectedRays)) {
      e.status = ElementStatus::Missing;
    } else if (e.figures.points < options.minRays) {
      e.status = ElementStatus::NotObserved;  // in view, but hidden behind clutter
    } else {
      const double deviation = std::fabs(e.medianSignedM);
      if (std::fabs(deviation - e.toleranceM) <= options.uncertaintyM)
        e.status = ElementStatus::Uncertain;
      else
        e.status = deviation > e.toleranceM ? ElementStatus::OutOfTolerance : ElementStatus::Within;
    }
  }
  // Points with no element within the band that stood in front of the model along their
  // sight line.
  std::vector<Vec3f> loose;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (deviations[i].triangle == kNoTriangle && lines[i].sight != Sight::Through)
      loose.push_back(points[i]);
  review.unexpected = clusterPoints(loose, clusterOptions);
  review.points = deviations;
  return review;
}

}  // namespace plumb
