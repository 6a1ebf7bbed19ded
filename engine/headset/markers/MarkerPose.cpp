#include "headset/markers/MarkerPose.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>

namespace plumb {

Eigen::Matrix4d rigidFit(const std::vector<Vec3d>& from, const std::vector<Vec3d>& to) {
  const std::size_t n = from.size();
  Vec3d a = Vec3d::Zero(), b = Vec3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    a += from[i];
    b += to[i];
  }
  a /= double(n);
  b /= double(n);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) h += (from[i] - a) * (to[i] - b).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = b - r * a;
  return m;
}

namespace {

struct Seen {
  const PackMarker* marker;
  std::array<Vec3d, 4> world, bim;
};

Vec3d apply(const Eigen::Matrix4d& m, const Vec3d& p) {
  return m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>();
}

double residualOf(const Seen& s, const Eigen::Matrix4d& T_bim_from_world) {
  double sum = 0;
  for (std::size_t k = 0; k < 4; ++k)
    sum += (apply(T_bim_from_world, s.world[k]) - s.bim[k]).squaredNorm();
  return std::sqrt(sum / 4);
}

/// One code's four corners fix all six degrees of freedom (its detection is rigid, so the fit
/// reproduces T_bim_from_marker * inverse(T_world_from_code)); several are fitted together.
Eigen::Matrix4d fitAll(const std::vector<const Seen*>& seen) {
  std::vector<Vec3d> world, bim;
  for (const Seen* s : seen) {
    world.insert(world.end(), s->world.begin(), s->world.end());
    bim.insert(bim.end(), s->bim.begin(), s->bim.end());
  }
  return rigidFit(world, bim);
}

}  // namespace

MarkerPose poseFromMarkers(const std::vector<PackMarker>& markers,
                           const std::vector<MarkerDetection>& detections,
                           const MarkerPoseOptions& options) {
  MarkerPose out;
  std::map<std::string, const PackMarker*> byId;
  for (const PackMarker& m : markers) byId[m.id] = &m;
  std::vector<Seen> seen;
  std::vector<std::string> unknown;
  for (const MarkerDetection& d : detections) {
    const auto it = byId.find(d.id);
    if (it == byId.end()) {
      unknown.push_back(d.id);
      continue;
    }
    Seen s{it->second, {}, it->second->cornersBim()};
    const std::array<Vec3d, 4> code = markerCornersInCodeFrame(it->second->sizeM);
    for (std::size_t k = 0; k < 4; ++k) s.world[k] = apply(d.T_world_from_code, code[k]);
    seen.push_back(s);
  }
  if (!unknown.empty()) {
    out.reason = "ignored codes that are not in the pack:";
    for (const std::string& id : unknown) out.reason += " '" + id + "'";
  }
  if (seen.empty()) {
    if (out.reason.empty()) out.reason = "no marker seen";
    return out;
  }
  std::vector<const Seen*> kept;
  kept.reserve(seen.size());
  for (const Seen& s : seen) kept.push_back(&s);
  std::vector<bool> rejected(seen.size(), false);
  Eigen::Matrix4d pose = fitAll(kept);
  // Reject the worst marker while it stands out, as long as three or more remain to vote.
  while (kept.size() >= 3) {
    std::vector<double> r;
    r.reserve(kept.size());
    for (const Seen* s : kept) r.push_back(residualOf(*s, pose));
    const auto worst = std::size_t(std::max_element(r.begin(), r.end()) - r.begin());
    // The worst one's residual against a fit of the others alone.
    std::vector<const Seen*> others;
    others.reserve(kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (k != worst) others.push_back(kept[k]);
    const Eigen::Matrix4d without = fitAll(others);
    std::vector<double> rest;
    rest.reserve(others.size());
    for (const Seen* s : others) rest.push_back(residualOf(*s, without));
    std::nth_element(rest.begin(), rest.begin() + long(rest.size() / 2), rest.end());
    const double median = rest[rest.size() / 2];
    const double off = residualOf(*kept[worst], without);
    if (off <= options.rejectM || off <= 3 * median) break;
    rejected[std::size_t(kept[worst] - seen.data())] = true;
    kept = others;
    pose = without;
  }
  if (kept.size() == 2) {
    // Two alone: each fixes a pose; they must agree, or either could be the displaced one.
    const double apart =
        std::max(residualOf(*kept[0], fitAll({kept[1]})), residualOf(*kept[1], fitAll({kept[0]})));
    if (apart > options.agreementM) {
      out.reason = "markers '" + kept[0]->marker->id + "' and '" + kept[1]->marker->id +
                   "' disagree by " + std::to_string(int(std::lround(apart * 1000))) +
                   " mm; one of them has moved";
      for (std::size_t i = 0; i < seen.size(); ++i)
        out.residuals.push_back({seen[i].marker->id, residualOf(seen[i], pose), rejected[i]});
      return out;
    }
  }
  out.found = true;
  out.T_bim_from_world = pose;
  out.used = int(kept.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    out.residuals.push_back({seen[i].marker->id, residualOf(seen[i], pose), rejected[i]});
    if (rejected[i])
      out.reason += std::string(out.reason.empty() ? "" : "; ") + "rejected marker '" +
                    seen[i].marker->id + "' (" +
                    std::to_string(int(std::lround(residualOf(seen[i], pose) * 1000))) + " mm off)";
  }
  return out;
}

}  // namespace plumb
