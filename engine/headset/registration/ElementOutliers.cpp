#include "headset/registration/ElementOutliers.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

float median(std::vector<float>& values) {
  const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

struct Pairs {
  std::vector<float> residuals;
  Vec3f normalSum = Vec3f::Zero();
};

ElementResidual summarise(std::uint32_t element, Pairs& pairs) {
  ElementResidual r;
  r.element = element;
  r.points = pairs.residuals.size();
  r.medianM = median(pairs.residuals);
  std::vector<float> deviations(pairs.residuals.size());
  for (std::size_t i = 0; i < deviations.size(); ++i)
    deviations[i] = std::fabs(pairs.residuals[i] - r.medianM);
  r.spreadM = 1.4826f * median(deviations);
  r.normal = pairs.normalSum.normalized();
  return r;
}

/// The worst element that `options` call an offset and that the other pairs can do without.
const ElementResidual* offsetToSetAside(const std::vector<ElementResidual>& residuals,
                                        const std::vector<ElementPair>& pairs,
                                        const ElementOutlierOptions& options) {
  std::size_t total = 0;
  for (const ElementResidual& r : residuals) total += r.points;
  for (const ElementResidual& r : residuals) {
    if (std::fabs(r.medianM) < options.minOffsetM) break;  // sorted: the rest are smaller
    const float standardError = 1.2533f * r.spreadM / std::sqrt(float(r.points));
    if (std::fabs(r.medianM) < options.minSignificance * standardError) continue;
    if (r.points < options.minPoints || double(r.points) < options.minShare * double(total))
      continue;
    // Alone off its place among the surfaces that fix the same direction: a room seen on two
    // walls across, one built off, leaves both about equally off, and which one moved is not
    // for the scan to say.
    bool alone = true;
    for (const ElementResidual& q : residuals)
      if (&q != &r && q.points >= options.minPoints &&
          std::fabs(q.normal.dot(r.normal)) > std::sqrt(0.5f) &&
          std::fabs(r.medianM) < options.minIsolation * std::fabs(q.medianM))
        alone = false;
    if (!alone) continue;
    std::size_t crossing = 0;
    for (const ElementPair& pair : pairs)
      if (pair.element != kNoPair && pair.element != r.element &&
          std::fabs(pair.normal.dot(r.normal)) > std::sqrt(0.5f))
        ++crossing;
    if (crossing >= options.minCrossingPoints) return &r;
  }
  return nullptr;
}

}  // namespace

std::vector<ElementResidual> elementResiduals(const std::vector<Vec3f>& source,
                                              const Eigen::Matrix4f& pose, const PackLevel& level,
                                              const RadiusGrid& grid, float pairRadiusM,
                                              std::vector<ElementPair>* pairs) {
  const Eigen::Matrix3f rotation = pose.topLeftCorner<3, 3>();
  const Vec3f t = pose.topRightCorner<3, 1>();
  std::map<std::uint32_t, Pairs> byElement;
  if (pairs) pairs->assign(source.size(), ElementPair{});
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Vec3f p = rotation * source[i] + t;
    std::uint32_t best = kNoPair;
    float bestD2 = pairRadiusM * pairRadiusM;
    grid.forEachWithin(p, pairRadiusM, [&](std::uint32_t j, float d2) {
      if (d2 < bestD2 || (d2 == bestD2 && j < best)) bestD2 = d2, best = j;
    });
    if (best == kNoPair) continue;
    const std::uint32_t element = level.elements[best];
    Pairs& on = byElement[element];
    on.residuals.push_back(level.normals[best].dot(p - level.points[best]));
    on.normalSum += level.normals[best];
    if (pairs) (*pairs)[i] = {element, level.normals[best]};
  }
  std::vector<ElementResidual> out;
  out.reserve(byElement.size());
  for (auto& [element, on] : byElement) out.push_back(summarise(element, on));
  std::stable_sort(out.begin(), out.end(), [](const ElementResidual& a, const ElementResidual& b) {
    return std::fabs(a.medianM) > std::fabs(b.medianM);
  });
  return out;
}

OutlierPolish polishAroundOutliers(const std::vector<Vec3f>& source, const PackLevel& level,
                                   const RadiusGrid& grid, const Eigen::Matrix4f& start,
                                   const IcpOptions& icp, const ElementOutlierOptions& options) {
  OutlierPolish out;
  std::vector<Vec3f> kept = source;
  out.pose = icpPointToPlane(kept, level.points, level.normals, grid, start, icp).transform;
  out.plainPose = out.pose;
  for (int round = 0; round < options.maxElements; ++round) {
    std::vector<ElementPair> pairs;
    const std::vector<ElementResidual> residuals =
        elementResiduals(kept, out.pose, level, grid, options.pairRadiusM, &pairs);
    const ElementResidual* offset = offsetToSetAside(residuals, pairs, options);
    if (!offset) break;
    out.setAside.push_back(*offset);
    std::vector<Vec3f> rest;
    for (std::size_t i = 0; i < kept.size(); ++i)
      if (pairs[i].element != offset->element) rest.push_back(kept[i]);
    kept.swap(rest);
    out.pose = icpPointToPlane(kept, level.points, level.normals, grid, out.pose, icp).transform;
  }
  if (out.setAside.empty()) return out;
  // Where the elements set aside lie, seen from the final pose.
  std::vector<ElementResidual> atFinal;
  for (const ElementResidual& r :
       elementResiduals(source, out.pose, level, grid, options.pairRadiusM))
    for (const ElementResidual& s : out.setAside)
      if (r.element == s.element) atFinal.push_back(r);
  out.setAside = atFinal;
  return out;
}

PackLevel withElementsMoved(const PackLevel& level, const std::vector<ElementResidual>& moved) {
  PackLevel out = level;
  for (std::size_t i = 0; i < out.points.size(); ++i)
    for (const ElementResidual& r : moved)
      if (out.elements[i] == r.element) out.points[i] += r.medianM * out.normals[i];
  return out;
}

}  // namespace plumb
