#include "headset/registration/PoseRefiner.h"

#include <algorithm>
#include <cmath>

#include "headset/registration/RegistrationFrames.h"

namespace plumb {
namespace {

/// The points of `cloud` on walls (normal within 60 degrees of horizontal): what fixes a pose
/// in plan. Floors and ceilings do not move when a pose slides, and would dilute the measure by
/// however far the wearer looked down.
std::vector<Vec3f> wallPoints(const FeatureCloud& cloud) {
  std::vector<Vec3f> out;
  for (std::size_t i = 0; i < cloud.points.size() && i < cloud.normals.size(); ++i)
    if (std::fabs(cloud.normals[i].z()) < 0.5f) out.push_back(cloud.points[i]);
  return out;
}

}  // namespace

PoseRefiner::PoseRefiner(const Pack& pack, const PackFile* file,
                         const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                         const PreparedScan& scan, const Vec3f& sensor,
                         const RegistrationOptions& options, WorkspaceBaseCache* cache)
    : pack_(pack),
      file_(file),
      workspaces_(workspaces),
      options_(options),
      sensor_(sensor),
      baseM_(float(pack.parameters.baseM)),
      distances_(scoreDistances(options, baseM_)),
      // Scores use a strided subset of the base scan (their sampling error stays under 1 %).
      scoreSource_(stridedSubset(scan.base.points, options.scoreSourcePoints)),
      icpSource_(stridedSubset(scan.fine.points, options.icpSourcePoints)),
      polishSource_(stridedSubset(scan.base.points, options.polishSourcePoints)),
      screenSource_(stridedSubset(scan.fine.points, options.screenSourcePoints)),
      quickSource_(stridedSubset(scan.fine.points, options.quickScreenPoints)),
      wallSource_(stridedSubset(wallPoints(scan.fine), options.firmnessPoints)),
      scanBaseGrid_(scan.base.points, distances_.onSurface.reachM),
      cache_(cache),
      bases_(workspaces.size()) {
  wide_.convergence = narrow_.convergence = polish_.convergence = options.icpConvergence;
  narrow_.robustScaleM = polish_.robustScaleM = options.icpRobustScaleM;
  for (float f : options.icpRadiusFactors) {
    const IcpPhase phase{f * baseM_, options.icpIterationsPerPhase};
    if (phase.radiusM > options.widePhaseFactor * baseM_) {
      wide_.phases.push_back(phase);
    } else {
      narrow_.phases.push_back(phase);
      polish_.phases.push_back({phase.radiusM, options.polishIterationsPerPhase});
    }
  }
  sightLines_.stepM = sightLines_.radiusM = baseM_;  // stepped and blocked at the base spacing
  if (options.coverageWhereLooked)
    viewed_.emplace(scan.base.points, sensor, options.viewedBinDeg, options.viewedMinPoints);
  if (options.hiddenMarginM > 0)
    depths_.emplace(scan.base.points, sensor, baseM_, options.hiddenMarginM, options.depthBinDeg);
}

PoseRefiner::~PoseRefiner() = default;

void PoseRefiner::loadBase(int w) {
  const auto at = std::size_t(w);
  bases_[at] = cache_ ? cache_->get(pack_, file_, at, distances_.fit)
                      : std::shared_ptr<const WorkspaceBase>(
                            loadWorkspaceBase(pack_, file_, at, distances_.fit));
}

ScoredPose PoseRefiner::score(int w, const Eigen::Matrix4f& pose) const {
  const WorkspaceBase& base = *bases_[std::size_t(w)];
  return score(w, pose, SurfaceCloud{base.level->points, base.level->normals, *base.grid});
}

ScoredPose PoseRefiner::score(int w, const Eigen::Matrix4f& pose, const SurfaceCloud& model) const {
  ScoredPose r;
  r.workspace = w;
  r.pose = pose;
  const Fitness fit = fitnessOf(scoreSource_, pose, model, distances_.fit, distances_.onSurface,
                                [&](const Vec3f& q) { return onOtherWorkspace(w, q); });
  r.fitness = fit.share;
  r.rmse = fit.rmse;
  // The score that decides between candidates is two-sided and tight: the scan must lie on
  // the model (within the last ICP radius) and the model around the headset must be seen.
  r.tightFitness = fit.tightShare;
  r.coverage =
      visibleCoverage(model, scanBaseGrid_, pose.inverse(), transformPoint(pose, sensor_),
                      options_.coverageGateM, distances_.onSurface, options_.coverageSamples,
                      sightLines_, viewed_ ? &*viewed_ : nullptr, depths_ ? &*depths_ : nullptr);
  r.score = harmonicMean(r.tightFitness, r.coverage);
  return r;
}

bool PoseRefiner::onOtherWorkspace(int w, const Vec3f& q) const {
  const auto reachM = float(pack_.parameters.fineM);
  const float planeM = distances_.tight;
  for (std::size_t v = 0; v < workspaces_.size(); ++v) {
    if (int(v) == w) continue;
    if (!pack_.workspaces[v].holds(q, reachM)) continue;
    const WorkspaceIndex& index = *workspaces_[v];
    bool on = false;
    index.fineGrid->forEachWithin(q, reachM, [&](std::uint32_t i, float) {
      if (!on && std::fabs(index.fine->normals[i].dot(q - index.fine->points[i])) <= planeM)
        on = true;
    });
    if (on) return true;
  }
  return false;
}

ExclusiveSupport PoseRefiner::exclusive(const ScoredPose& a, const ScoredPose& b) const {
  // Each pose is credited with what the rest of the building explains at it, as its fitness
  // is: a scan that sees through a door must not favour the pose that puts a wall there.
  return exclusiveSupport(
      scoreSource_, a.pose, *bases_[std::size_t(a.workspace)]->grid, b.pose,
      *bases_[std::size_t(b.workspace)]->grid, distances_.fit,
      [&](const Vec3f& q) { return onOtherWorkspace(a.workspace, q); },
      [&](const Vec3f& q) { return onOtherWorkspace(b.workspace, q); });
}

Eigen::Matrix4f PoseRefiner::alignWide(int w, const YawPose& start) const {
  const WorkspaceIndex& ws = *workspaces_[std::size_t(w)];
  if (wide_.phases.empty()) return start.matrix();
  return icpPointToPlane(icpSource_, ws.fine->points, ws.fine->normals, *ws.fineGrid,
                         start.matrix(), wide_)
      .transform;
}

ScoredPose PoseRefiner::refine(int w, const YawPose& start) const {
  const WorkspaceBase& base = *bases_[std::size_t(w)];
  // A few thousand points fix six unknowns well; the winner is polished afterwards.
  Eigen::Matrix4f pose = alignWide(w, start);
  if (!narrow_.phases.empty())
    pose = icpPointToPlane(icpSource_, base.level->points, base.level->normals, *base.grid, pose,
                           narrow_)
               .transform;
  return score(w, pose);
}

ScoredPose PoseRefiner::polish(const ScoredPose& leader) const {
  const WorkspaceBase& base = *bases_[std::size_t(leader.workspace)];
  const OutlierPolish polished = polishAroundOutliers(
      polishSource_, *base.level, *base.grid, leader.pose, polish_, options_.polishOutliers);
  ScoredPose plain = score(leader.workspace, polished.plainPose);
  if (polished.setAside.empty()) return plain;
  // Scored against the model as built, so that an honest pose does not lose to the pulled one;
  // but never above the pulled pose's score against the design, so that a wrong pose cannot
  // explain its misfit away by moving elements.
  const PackLevel asBuilt = withElementsMoved(*base.level, polished.setAside);
  const RadiusGrid grid(asBuilt.points, distances_.fit);
  ScoredPose built =
      score(leader.workspace, polished.pose, SurfaceCloud{asBuilt.points, asBuilt.normals, grid});
  if (built.score <= plain.score) return built;
  plain.pose = polished.pose;
  return plain;
}

double PoseRefiner::firmness(const ScoredPose& p) const {
  const WorkspaceBase& base = *bases_[std::size_t(p.workspace)];
  const SurfaceCloud model{base.level->points, base.level->normals, *base.grid};
  const auto tightAt = [&](const Eigen::Matrix4f& pose) {
    return fitnessOf(wallSource_, pose, model, distances_.fit, distances_.onSurface).tightShare;
  };
  const double at = tightAt(p.pose);
  if (at <= 0) return 0;
  std::vector<Eigen::Matrix4f> moves;
  for (int k = 0; k < 8; ++k) {
    const float a = float(k) * 0.7853982f;
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topRightCorner<3, 1>() = options_.firmShiftM * Vec3f(std::cos(a), std::sin(a), 0.0f);
    moves.push_back(m);
  }
  const Vec3f place = transformPoint(p.pose, sensor_);
  for (const float sign : {-1.0f, 1.0f})
    moves.push_back(turnAbout(place, sign * options_.firmTurnDeg * 0.01745329f));
  double weakest = 1.0;
  for (const Eigen::Matrix4f& m : moves)
    weakest = std::min(weakest, 1.0 - tightAt(m * p.pose) / at);
  return std::max(0.0, weakest);
}

double PoseRefiner::screen(int w, const Eigen::Matrix4f& pose) const {
  return shareWithin(screenSource_, pose, *workspaces_[std::size_t(w)]->fineGrid, screenM());
}

double PoseRefiner::quickScreen(int w, const Eigen::Matrix4f& pose) const {
  return shareWithin(quickSource_, pose, *workspaces_[std::size_t(w)]->fineGrid, screenM());
}

float PoseRefiner::screenM() const {
  return options_.icpRadiusFactors.empty() ? distances_.fit
                                           : options_.icpRadiusFactors.front() * baseM_;
}

}  // namespace plumb
