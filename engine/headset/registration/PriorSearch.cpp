#include "headset/registration/PriorSearch.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "headset/registration/PoseSeparation.h"
#include "headset/registration/RegistrationFrames.h"

namespace plumb {
namespace {

constexpr float kRadPerDeg = 3.14159265f / 180.0f;

struct ScreenedStart {
  int workspace = -1;
  Eigen::Matrix4f pose;
  double share = 0;
};

/// Each start screened in each workspace searched whose bounds hold the place it puts the
/// headset, best first.
std::vector<ScreenedStart> screenedStarts(const std::vector<Eigen::Matrix4f>& starts,
                                          const std::vector<int>& workspaces, const Pack& pack,
                                          const PoseRefiner& refiner) {
  std::vector<ScreenedStart> all;
  for (const int w : workspaces)
    for (const Eigen::Matrix4f& pose : starts)
      if (pack.workspaces[std::size_t(w)].holds(transformPoint(pose, refiner.sensor())))
        all.push_back({w, pose, 0.0});
  tbb::parallel_for(std::size_t(0), all.size(), [&](std::size_t i) {
    all[i].share = refiner.quickScreen(all[i].workspace, all[i].pose);
  });
  std::stable_sort(all.begin(), all.end(), [](const ScreenedStart& a, const ScreenedStart& b) {
    return a.share > b.share;
  });
  return all;
}

/// The starts worth aligning beside `leader` (aligned from the best start): those that explain at
/// least options.alternativeScreenShare of what it explains, distinct from it and from each other
/// (a start at a kept one's place, in any workspace, is the same answer), at most
/// options.priorStarts - 1, best first.
std::vector<ScreenedStart> rivalStarts(const std::vector<ScreenedStart>& screened,
                                       const ScreenedStart& leader, const PoseRefiner& refiner,
                                       const RegistrationOptions& o) {
  const double leaderShare = refiner.quickScreen(leader.workspace, leader.pose);
  std::vector<ScreenedStart> kept;
  for (const ScreenedStart& s : screened) {
    if (int(kept.size()) + 1 >= o.priorStarts || s.share < o.alternativeScreenShare * leaderShare)
      break;
    const auto same = [&](const Eigen::Matrix4f& pose) {
      return !distinctPoses(pose, s.pose, o.distinctPose, refiner.sensor());
    };
    if (same(leader.pose) ||
        std::any_of(kept.begin(), kept.end(), [&](const ScreenedStart& k) { return same(k.pose); }))
      continue;
    kept.push_back(s);
  }
  return kept;
}

/// The rivals aligned by ICP's wide phases, those that come to rest distinct from the leader
/// and from each other refined and scored (in a room the prior does not pin down: a corridor
/// alike along its length); the others are the leader's own pose found again.
std::vector<ScoredPose> distinctRivals(const std::vector<ScreenedStart>& rivals,
                                       const ScreenedStart& leader, PoseRefiner& refiner,
                                       const RegistrationOptions& o) {
  std::vector<ScreenedStart> aligned(rivals);
  tbb::parallel_for(std::size_t(0), aligned.size(), [&](std::size_t i) {
    aligned[i].pose = refiner.alignWide(aligned[i].workspace, yawPoseOf(aligned[i].pose));
  });
  std::vector<ScreenedStart> kept;
  const auto distinct = [&](const Eigen::Matrix4f& a, const Eigen::Matrix4f& b) {
    return distinctPoses(a, b, o.distinctPose, refiner.sensor());
  };
  for (const ScreenedStart& a : aligned)
    if (distinct(a.pose, leader.pose) &&
        std::all_of(kept.begin(), kept.end(),
                    [&](const ScreenedStart& k) { return distinct(k.pose, a.pose); }))
      kept.push_back(a);
  std::vector<int> loaded;
  for (const ScreenedStart& k : kept)
    if (k.workspace != leader.workspace &&
        std::find(loaded.begin(), loaded.end(), k.workspace) == loaded.end())
      loaded.push_back(k.workspace);
  tbb::parallel_for(std::size_t(0), loaded.size(),
                    [&](std::size_t i) { refiner.loadBase(loaded[i]); });
  std::vector<ScoredPose> out(kept.size());
  tbb::parallel_for(std::size_t(0), kept.size(), [&](std::size_t i) {
    out[i] = refiner.refine(kept[i].workspace, yawPoseOf(kept[i].pose));
  });
  return out;
}

}  // namespace

std::vector<int> workspacesNear(const Pack& pack, const Vec3f& place, float radiusM,
                                const RegistrationPrior& prior) {
  std::vector<int> out;
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w)
    if (prior.allows(int(w)) && pack.workspaces[w].holds(place, radiusM)) out.push_back(int(w));
  return out;
}

std::vector<Eigen::Matrix4f> priorStarts(const Eigen::Matrix4f& expected, const Vec3f& sensor,
                                         const PosePrior& prior, float stepM) {
  const Vec3f place = transformPoint(expected, sensor);
  const int steps = stepM > 0 ? int(std::floor(prior.radiusM / stepM + 1e-4f)) : 0;
  std::vector<float> turns = {0.0f};
  if (prior.headingDeg > 0) turns = {0.0f, -prior.headingDeg, prior.headingDeg};
  std::vector<Eigen::Matrix4f> starts;
  for (const float turnDeg : turns) {
    const Eigen::Matrix4f turned = turnAbout(place, turnDeg * kRadPerDeg) * expected;
    for (int i = -steps; i <= steps; ++i) {
      for (int j = -steps; j <= steps; ++j) {
        const Vec3f shift(float(i) * stepM, float(j) * stepM, 0.0f);
        if (shift.norm() > prior.radiusM + 1e-4f) continue;
        Eigen::Matrix4f start = turned;
        start.topRightCorner<3, 1>() += shift;
        starts.push_back(start);
      }
    }
  }
  return starts;
}

PriorSearchResult searchNearPrior(const Eigen::Matrix4f& expected, const Pack& pack,
                                  PoseRefiner& refiner, const RegistrationOptions& o) {
  PriorSearchResult result;
  const PosePrior& prior = *o.prior.pose;
  const Vec3f place = transformPoint(expected, refiner.sensor());
  result.workspaces = workspacesNear(pack, place, prior.radiusM, o.prior);
  if (result.workspaces.empty()) return result;
  const std::vector<ScreenedStart> screened =
      screenedStarts(priorStarts(expected, refiner.sensor(), prior, o.priorStepM),
                     result.workspaces, pack, refiner);
  if (screened.empty() || screened.front().share <= 0) {
    result.workspaces.clear();
    return result;
  }
  // The leader's wide alignment, then its polish: the narrow phases from the larger subset.
  ScreenedStart leader = screened.front();
  refiner.loadBase(leader.workspace);
  leader.pose = refiner.alignWide(leader.workspace, yawPoseOf(leader.pose));
  const std::vector<ScreenedStart> rivals = rivalStarts(screened, leader, refiner, o);
  ScoredPose aligned;
  aligned.workspace = leader.workspace;
  aligned.pose = leader.pose;
  std::vector<ScoredPose> outcomes{refiner.polish(aligned)};
  for (const ScoredPose& rival : distinctRivals(rivals, leader, refiner, o))
    outcomes.push_back(rival);
  // A rival that scores better wins, polished.
  const auto best =
      std::max_element(outcomes.begin(), outcomes.end(),
                       [](const ScoredPose& x, const ScoredPose& y) { return x.score < y.score; });
  if (best != outcomes.begin()) {
    *best = refiner.polish(*best);
    std::iter_swap(outcomes.begin(), best);
  }
  result.settled = settledFrom(outcomes, std::vector<char>(outcomes.size(), 1), refiner, o);
  const Eigen::Matrix4f& found = result.settled.best.pose;
  result.movedM = (transformPoint(found, refiner.sensor()) - place).norm();
  const float turn = yawPoseOf(found).yawRad - yawPoseOf(expected).yawRad;
  result.turnedDeg = std::fabs(std::remainder(turn, 2.0f * 3.14159265f)) / kRadPerDeg;
  return result;
}

}  // namespace plumb
