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
  // Each element's points, their deviations and the normals of their nearest triangles.
  const TriangleMesh& mesh = model.mesh;
  std::vector<std::vector<Vec3f>> elementPoints(elementCount), elementNormals(elementCount);
  std::vector<std::vector<float>> elementSigned(elementCount);
  // The points whose sight line meets the element first in the model: they fix its position.
  // Points of a neighbouring surface that happen to lie near its edge do not.
  std::vector<std::vector<Vec3f>> sightNormals(elementCount);
  std::vector<std::vector<float>> sightSigned(elementCount);
  std::vector<Vec3f> definedPoints, definedNormals;
  std::vector<float> definedResiduals;
  std::vector<std::uint32_t> definedElements;
  for (std::size_t i = 0; i < deviations.size(); ++i) {
    const PointDeviation& d = deviations[i];
    if (d.element >= elementCount) continue;
    const Vec3f& n = scene.unitNormal(d.triangle);
    elementPoints[d.element].push_back(points[i]);
    elementNormals[d.element].push_back(n);
    elementSigned[d.element].push_back(d.signedM);
    // ... seen face on: at grazing incidence the Long Throw's range noise grows fourfold and
    // depth-edge (flying) pixels pile up in front of the surface.
    const Vec3f ray = (points[i] - viewpoints[i]).normalized();
    if (lines[i].element == d.element && d.signDefined &&
        std::fabs(ray.dot(n)) >= options.minIncidenceCos) {
      sightNormals[d.element].push_back(n);
      sightSigned[d.element].push_back(d.signedM);
    }
    if (d.signDefined) {
      definedPoints.push_back(points[i]);
      definedNormals.push_back(n);
      definedResiduals.push_back(d.signedM);
      definedElements.push_back(d.element);
    }
  }
  review.registration =
      poseUncertainty(definedPoints, definedNormals, definedResiduals, definedElements);
  progress.update("measuring visible areas", 0.0);
  const std::vector<VisibleArea> areas =
      visibleAreas(scene, model.triangleElement, elementPoints, viewpoints, options.visibleRangeM,
                   options.areaSampleM);
  // Element extents, for the nominal sizes of DIN 18202 Table 1.
  std::vector<Vec3f> lo(elementCount, Vec3f::Constant(1e30f)),
      hi(elementCount, Vec3f::Constant(-1e30f));
  for (std::size_t t = 0; t < mesh.triangles.size() && t < model.triangleElement.size(); ++t) {
    const std::uint32_t e = model.triangleElement[t];
    if (e >= elementCount) continue;
    for (std::uint32_t v : mesh.triangles[t]) {
      lo[e] = lo[e].cwiseMin(mesh.vertices[v]);
      hi[e] = hi[e].cwiseMax(mesh.vertices[v]);
    }
  }
  for (std::size_t k = 0; k < elementCount; ++k) {
    ElementReview& e = out[k];
    e.figures = figures[k];
    std::vector<float> v = elementSigned[k];
    if (!v.empty()) {
      std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
      e.medianSignedM = v[v.size() / 2];
    }
    if (!elementPoints[k].empty()) {
      e.displacementM = elementDisplacement(sightNormals[k], sightSigned[k]);
      e.positionDeviationM = e.displacementM.norm();
    }
    // The size its position is checked over: the element's largest extent. A slab, checked in
    // elevation, runs under many rooms and one sweep checks one room of it: for elements checked
    // in elevation it is the extent of what the capture saw.
    e.nominalSizeM = hi[k].x() >= lo[k].x() ? double((hi[k] - lo[k]).maxCoeff()) : 0.0;
    ElementTolerance tolerance =
        toleranceFor(options.tolerances, model.elements[k].type, e.nominalSizeM);
    if (!elementPoints[k].empty() && tolerance.positionBasis == PositionBasis::Din18202Elevation) {
      Vec3f seenLo = Vec3f::Constant(1e30f), seenHi = Vec3f::Constant(-1e30f);
      for (const Vec3f& p : elementPoints[k])
        seenLo = seenLo.cwiseMin(p), seenHi = seenHi.cwiseMax(p);
      e.nominalSizeM = double((seenHi - seenLo).maxCoeff());
      tolerance = toleranceFor(options.tolerances, model.elements[k].type, e.nominalSizeM);
    }
    e.toleranceM = tolerance.positionM;
    e.toleranceBasis = tolerance.basis;
    e.visibleAreaM2 = areas[k].visibleM2;
    e.observedAreaM2 = areas[k].observedM2;
    e.observedShare = e.visibleAreaM2 > 0 ? std::min(1.0, e.observedAreaM2 / e.visibleAreaM2) : 0.0;
    if (!elementPoints[k].empty()) {
      // Flatness is of the surface itself: points standing well off it (clutter against a
      // wall, flying pixels at edges) are not its undulation.
      std::vector<Vec3f> facePoints, faceNormals;
      std::vector<float> faceSigned;
      for (std::size_t i = 0; i < elementPoints[k].size(); ++i) {
        if (std::fabs(elementSigned[k][i] - e.medianSignedM) > options.flatnessWindowM) continue;
        facePoints.push_back(elementPoints[k][i]);
        faceNormals.push_back(elementNormals[k][i]);
        faceSigned.push_back(elementSigned[k][i]);
      }
      if (!facePoints.empty())
        e.flatness =
            straightedgeFlatness(facePoints, faceSigned, faceNormals, options.flatnessSpacingM);
      e.flatnessLimitM = flatnessLimitM(tolerance.flatness, options.flatnessSpacingM);
      // The uncertainty along the element's main normal, at the centre of its points.
      std::map<std::array<int, 3>, std::size_t> normalVotes;
      Vec3d centre = Vec3d::Zero();
      for (std::size_t i = 0; i < elementPoints[k].size(); ++i) {
        const Vec3f& n = elementNormals[k][i];
        ++normalVotes[{int(std::lround(n.x() * 10)), int(std::lround(n.y() * 10)),
                       int(std::lround(n.z() * 10))}];
        centre += elementPoints[k][i].cast<double>();
      }
      centre /= double(elementPoints[k].size());
      const auto best =
          std::max_element(normalVotes.begin(), normalVotes.end(),
                           [](const auto& a, const auto& b) { return a.second < b.second; });
      const Vec3d normal = Vec3d(best->first[0], best->first[1], best->first[2]).normalized();
      e.uncertaintyM =
          std::max(options.minUncertaintyM, 2.0 * review.registration.sigmaAlong(centre, normal));
      e.absorbedShare = review.registration.absorbedShare(std::uint32_t(k), centre, normal);
    } else {
      e.uncertaintyM = options.minUncertaintyM;
    }
    if (e.expectedRays < options.minRays) {
      e.status = ElementStatus::NotObserved;
    } else if (double(e.throughRays) >= options.missingShare * double(e.expectedRays)) {
      e.status = ElementStatus::Missing;
    } else if (e.figures.points < options.minRays) {
      e.status = ElementStatus::NotObserved;  // in view, but hidden behind clutter
    } else {
      const double deviation = e.positionDeviationM;
      const FlatnessVerdict flat = flatnessVerdict(e.flatness, e.flatnessLimitM);
      if (deviation > e.toleranceM + e.uncertaintyM || flat == FlatnessVerdict::NotFlat)
        e.status = ElementStatus::OutOfTolerance;
      else if (deviation >= e.toleranceM - e.uncertaintyM || flat == FlatnessVerdict::Doubtful ||
               e.absorbedShare > options.maxAbsorbedShare)
        e.status = ElementStatus::Uncertain;  // near the limit, or it fixes the pose itself
      else
        e.status = ElementStatus::Within;
    }
  }
  // Points with no element within the band that stood in front of the model along their
  // sight line.
  std::vector<Vec3f> loose;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (deviations[i].triangle == kNoTriangle && lines[i].sight != Sight::Through)
      loose.push_back(points[i]);
  review.unexpected = clusterPoints(loose, clusterOptions);
  for (UnexpectedCluster& c : review.unexpected) {
    const ClosestPoint nearest =
        scene.closest(Vec3f(c.centroid.x(), c.centroid.y(), c.boundsMin.z()), kNearestElementM);
    if (nearest.found() && nearest.triangle < model.triangleElement.size())
      c.nearestElement = model.triangleElement[nearest.triangle];
  }
  review.points = std::move(deviations);
  return review;
}

}  // namespace plumb
