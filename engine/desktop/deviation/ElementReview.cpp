#include "desktop/deviation/ElementReview.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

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

}  // namespace

std::vector<ElementReview> reviewElements(const Model& model, const RayScene& scene,
                                          const std::vector<Vec3f>& points,
                                          const std::vector<Vec3f>& viewpoints,
                                          const ReviewOptions& options, const Progress& progress) {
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

  std::vector<ElementReview> out(elementCount);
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
  return out;
}

}  // namespace plumb
