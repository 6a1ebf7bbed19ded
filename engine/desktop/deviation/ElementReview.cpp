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

/// How far an unexpected cluster's linked element may lie.
constexpr float kNearestElementM = 5.0f;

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

/// Each point's sight line from its viewpoint: the element it meets first in the model, and
/// whether the point lies on it, beyond it (the element is not there) or short of it (clutter).
std::vector<SightLine> traceSightLines(const Model& model, const RayScene& scene,
                                       const std::vector<Vec3f>& points,
                                       const std::vector<Vec3f>& viewpoints,
                                       const ReviewOptions& options, const Progress& progress) {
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
      // How far beyond the element the point lies, across its surface: a wall built a few
      // centimetres back, seen at a slant, puts its points further along the sight line.
      const float beyondM = (range - hit.distance) * std::fabs(hit.normal.dot(direction));
      if (beyondM > options.throughM)
        s.sight = Sight::Through;
      else if (std::fabs(range - hit.distance) <= options.bandM)
        s.sight = Sight::Seen;
      else
        s.sight = Sight::Short;  // something stood in front of it (clutter)
    }
  });
  scene.countRays(points.size());
  return lines;
}

/// Each element's points, their deviations and the normals of their nearest triangles; and
/// those whose sight line meets the element first, face on, which fix its position (points of
/// a neighbouring surface near its edge do not).
struct ElementSamples {
  std::vector<std::vector<Vec3f>> points, normals, sightNormals;
  std::vector<std::vector<float>> signedM, sightSigned;
};

ElementSamples gatherSamples(const RayScene& scene, const std::vector<Vec3f>& points,
                             const std::vector<Vec3f>& viewpoints,
                             const std::vector<PointDeviation>& deviations,
                             const std::vector<SightLine>& lines, std::size_t elementCount,
                             const ReviewOptions& options, PoseUncertainty& registration) {
  ElementSamples s;
  s.points.resize(elementCount);
  s.normals.resize(elementCount);
  s.sightNormals.resize(elementCount);
  s.signedM.resize(elementCount);
  s.sightSigned.resize(elementCount);
  std::vector<Vec3f> definedPoints, definedNormals;
  std::vector<float> definedResiduals;
  std::vector<std::uint32_t> definedElements;
  for (std::size_t i = 0; i < deviations.size(); ++i) {
    const PointDeviation& d = deviations[i];
    if (d.element >= elementCount) continue;
    const Vec3f& n = scene.unitNormal(d.triangle);
    s.points[d.element].push_back(points[i]);
    s.normals[d.element].push_back(n);
    s.signedM[d.element].push_back(d.signedM);
    // ... seen face on: at grazing incidence the Long Throw's range noise grows fourfold and
    // depth-edge (flying) pixels pile up in front of the surface.
    const Vec3f ray = (points[i] - viewpoints[i]).normalized();
    if (lines[i].element == d.element && d.signDefined &&
        std::fabs(ray.dot(n)) >= options.minIncidenceCos) {
      s.sightNormals[d.element].push_back(n);
      s.sightSigned[d.element].push_back(d.signedM);
    }
    if (d.signDefined) {
      definedPoints.push_back(points[i]);
      definedNormals.push_back(n);
      definedResiduals.push_back(d.signedM);
      definedElements.push_back(d.element);
    }
  }
  registration = poseUncertainty(definedPoints, definedNormals, definedResiduals, definedElements);
  return s;
}

/// The tolerance of element `k` (DIN 18202 Table 1 by nominal size): its largest extent. A slab,
/// checked in elevation, runs under many rooms and one sweep checks one room of it: for elements
/// checked in elevation the size is the extent of what the capture saw. Sets e.nominalSizeM.
ElementTolerance toleranceOf(const Model& model, std::size_t k, const Eigen::AlignedBox3f& box,
                             const std::vector<Vec3f>& seen, const ReviewOptions& options,
                             ElementReview& e) {
  e.nominalSizeM = box.isEmpty() ? 0.0 : double(box.sizes().maxCoeff());
  ElementTolerance tolerance =
      toleranceFor(options.tolerances, model.elements[k].type, e.nominalSizeM);
  if (!seen.empty() && tolerance.positionBasis == PositionBasis::Din18202Elevation) {
    Vec3f seenLo = Vec3f::Constant(1e30f), seenHi = Vec3f::Constant(-1e30f);
    for (const Vec3f& p : seen) seenLo = seenLo.cwiseMin(p), seenHi = seenHi.cwiseMax(p);
    e.nominalSizeM = double((seenHi - seenLo).maxCoeff());
    tolerance = toleranceFor(options.tolerances, model.elements[k].type, e.nominalSizeM);
  }
  return tolerance;
}

/// Flatness of the surface itself: points standing well off it (clutter against a wall,
/// flying pixels at edges) are not its undulation.
Flatness surfaceFlatness(const std::vector<Vec3f>& points, const std::vector<Vec3f>& normals,
                         const std::vector<float>& signedM, double medianSignedM,
                         const ReviewOptions& options) {
  std::vector<Vec3f> facePoints, faceNormals;
  std::vector<float> faceSigned;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (std::fabs(signedM[i] - medianSignedM) > options.flatnessWindowM) continue;
    facePoints.push_back(points[i]);
    faceNormals.push_back(normals[i]);
    faceSigned.push_back(signedM[i]);
  }
  if (facePoints.empty()) return Flatness{};
  return straightedgeFlatness(facePoints, faceSigned, faceNormals, options.flatnessSpacingM);
}

/// The element's main normal (the most common of its points' normals, to a tenth) and the
/// centre of its points.
std::pair<Vec3d, Vec3d> mainNormalAndCentre(const std::vector<Vec3f>& points,
                                            const std::vector<Vec3f>& normals) {
  std::map<std::array<int, 3>, std::size_t> normalVotes;
  Vec3d centre = Vec3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3f& n = normals[i];
    ++normalVotes[{int(std::lround(n.x() * 10)), int(std::lround(n.y() * 10)),
                   int(std::lround(n.z() * 10))}];
    centre += points[i].cast<double>();
  }
  centre /= double(points.size());
  const auto best =
      std::max_element(normalVotes.begin(), normalVotes.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  return {Vec3d(best->first[0], best->first[1], best->first[2]).normalized(), centre};
}

/// The element's status from its figures.
ElementStatus statusOf(const ElementReview& e, const ReviewOptions& options) {
  if (e.expectedRays < options.minRays) return ElementStatus::NotObserved;
  if (double(e.throughRays) >= options.missingShare * double(e.expectedRays))
    return ElementStatus::Missing;
  if (e.figures.points < options.minRays)
    return ElementStatus::NotObserved;  // in view, but hidden behind clutter
  const double deviation = e.positionDeviationM;
  const FlatnessVerdict flat = flatnessVerdict(e.flatness, e.flatnessLimitM);
  if (deviation > e.toleranceM + e.uncertaintyM || flat == FlatnessVerdict::NotFlat)
    return ElementStatus::OutOfTolerance;
  if (deviation >= e.toleranceM - e.uncertaintyM || flat == FlatnessVerdict::Doubtful ||
      e.absorbedShare > options.maxAbsorbedShare)
    return ElementStatus::Uncertain;  // near the limit, or it fixes the pose itself
  return ElementStatus::Within;
}

/// Element `k`'s review from its samples: position, tolerance, areas, flatness, uncertainty
/// and status (its ray counts are set already).
void judgeElement(const Model& model, std::size_t k, const ElementSamples& samples,
                  const Eigen::AlignedBox3f& box, const VisibleArea& area,
                  const PoseUncertainty& registration, const ReviewOptions& options,
                  ElementReview& e) {
  const std::vector<Vec3f>& points = samples.points[k];
  std::vector<float> v = samples.signedM[k];
  if (!v.empty()) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    e.medianSignedM = v[v.size() / 2];
  }
  if (!points.empty()) {
    e.displacementM = elementDisplacement(samples.sightNormals[k], samples.sightSigned[k]);
    e.positionDeviationM = e.displacementM.norm();
  }
  const ElementTolerance tolerance = toleranceOf(model, k, box, points, options, e);
  e.toleranceM = tolerance.positionM;
  e.toleranceBasis = tolerance.basis;
  e.visibleAreaM2 = area.visibleM2;
  e.observedAreaM2 = area.observedM2;
  e.observedShare = e.visibleAreaM2 > 0 ? std::min(1.0, e.observedAreaM2 / e.visibleAreaM2) : 0.0;
  e.uncertaintyM = options.minUncertaintyM;
  if (!points.empty()) {
    e.flatness =
        surfaceFlatness(points, samples.normals[k], samples.signedM[k], e.medianSignedM, options);
    e.flatnessLimitM = flatnessLimitM(tolerance.flatness, options.flatnessSpacingM);
    // The uncertainty along the element's main normal, at the centre of its points.
    const auto [normal, centre] = mainNormalAndCentre(points, samples.normals[k]);
    e.uncertaintyM =
        std::max(options.minUncertaintyM, 2.0 * registration.sigmaAlong(centre, normal));
    e.absorbedShare = registration.absorbedShare(std::uint32_t(k), centre, normal);
  }
  e.status = statusOf(e, options);
}

/// Clusters of points with no element within the band that stood in front of the model along
/// their sight line, each linked to the nearest element below its centre.
std::vector<UnexpectedCluster> unexpectedClusters(const Model& model, const RayScene& scene,
                                                  const std::vector<Vec3f>& points,
                                                  const std::vector<PointDeviation>& deviations,
                                                  const std::vector<SightLine>& lines,
                                                  const ClusterOptions& clusterOptions) {
  std::vector<Vec3f> loose;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (deviations[i].triangle == kNoTriangle && lines[i].sight != Sight::Through)
      loose.push_back(points[i]);
  std::vector<UnexpectedCluster> clusters = clusterPoints(loose, clusterOptions);
  for (UnexpectedCluster& c : clusters) {
    const ClosestPoint nearest =
        scene.closest(Vec3f(c.centroid.x(), c.centroid.y(), c.boundsMin.z()), kNearestElementM);
    if (nearest.found() && nearest.triangle < model.triangleElement.size())
      c.nearestElement = model.triangleElement[nearest.triangle];
  }
  return clusters;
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
  const std::vector<SightLine> lines =
      traceSightLines(model, scene, points, viewpoints, options, progress);
  DeviationOptions nearest;
  nearest.maxDistanceM = options.bandM;
  std::vector<PointDeviation> deviations =
      pointDeviations(scene, model.triangleElement, points, nearest, progress);

  CaptureReview review;
  std::vector<ElementReview>& out = review.elements;
  out.resize(elementCount);
  for (const SightLine& s : lines) {
    if (s.element >= elementCount) continue;
    ElementReview& e = out[s.element];
    ++e.expectedRays;
    e.throughRays += s.sight == Sight::Through ? 1 : 0;
  }
  const std::vector<ElementDeviation> figures = elementDeviations(deviations, elementCount);
  const ElementSamples samples = gatherSamples(scene, points, viewpoints, deviations, lines,
                                               elementCount, options, review.registration);
  progress.update("measuring visible areas", 0.0);
  const std::vector<VisibleArea> areas =
      visibleAreas(scene, model.triangleElement, samples.points, viewpoints, options.visibleRangeM,
                   options.areaSampleM);
  const std::vector<Eigen::AlignedBox3f> boxes = elementBounds(model);
  for (std::size_t k = 0; k < elementCount; ++k) {
    out[k].figures = figures[k];
    judgeElement(model, k, samples, boxes[k], areas[k], review.registration, options, out[k]);
  }
  review.unexpected = unexpectedClusters(model, scene, points, deviations, lines, clusterOptions);
  review.points = std::move(deviations);
  return review;
}

}  // namespace plumb
