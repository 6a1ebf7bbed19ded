#include "headset/registration/RefinementStages.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "headset/registration/RegistrationFrames.h"
#include "headset/registration/RoomSlides.h"

namespace plumb {
namespace {

/// The turns about the room's centre worth trying: half a turn, and quarter turns too in a
/// room about as wide as it is deep.
std::vector<Eigen::Matrix4f> symmetricTurns(const PackWorkspace& room, float quarterTurnAspect) {
  const Vec3f centre = 0.5f * (room.boundsMin + room.boundsMax);
  const Vec3f extent = room.boundsMax - room.boundsMin;
  const bool squarish =
      std::min(extent.x(), extent.y()) > quarterTurnAspect * std::max(extent.x(), extent.y());
  std::vector<Eigen::Matrix4f> turns;
  for (int quarter = 1; quarter <= 3; ++quarter)
    if (quarter == 2 || squarish) turns.push_back(turnAbout(centre, float(quarter) * 1.5707963f));
  return turns;
}

}  // namespace

std::vector<ScoredPose> refineLeaders(const PrecisionStageResult& precision, PoseRefiner& refiner,
                                      const RegistrationOptions& o) {
  std::vector<int> leaders;
  for (const RegistrationCandidate& c : precision.candidates) {
    if (int(leaders.size()) >= o.refinedCandidates || c.fineFitness <= 0) break;
    leaders.push_back(c.workspace);
  }
  // Refinements are independent of each other: each is collected in its own slot so the
  // result does not depend on the thread count.
  std::vector<ScoredPose> refined(leaders.size());
  tbb::parallel_for(std::size_t(0), leaders.size(), [&](std::size_t i) {
    const int w = leaders[i];
    refiner.loadBase(w);
    refined[i] = refiner.refine(w, precision.poses[std::size_t(w)].best);
  });
  std::stable_sort(refined.begin(), refined.end(),
                   [](const ScoredPose& x, const ScoredPose& y) { return x.score > y.score; });
  return refined;
}

std::vector<Alternative> sameRoomAlternatives(const ScoredPose& leader, const StagePose& ransac,
                                              const PackWorkspace& room, const PoseRefiner& refiner,
                                              const RegistrationOptions& o, bool withSlides) {
  std::vector<Alternative> out;
  if (ransac.hasRunnerUp) out.push_back({ransac.runnerUp, true});
  // Turned: the leader, and RANSAC's other pose (which may prove the better one once refined,
  // and then its turns are the ones that could tie with it).
  std::vector<Eigen::Matrix4f> turnedFrom = {leader.pose};
  if (ransac.hasRunnerUp) turnedFrom.push_back(ransac.runnerUp.matrix());
  const double leaderShare = refiner.screen(leader.workspace, leader.pose);
  const std::vector<Eigen::Matrix4f> turns = symmetricTurns(room, o.quarterTurnAspect);
  for (const Eigen::Matrix4f& from : turnedFrom) {
    for (const Eigen::Matrix4f& turn : turns) {
      const YawPose start = yawPoseOf(turn * from);
      if (refiner.screen(leader.workspace, start.matrix()) >=
          o.alternativeScreenShare * leaderShare)
        out.push_back({start, false});
    }
  }
  if (!withSlides) return out;
  for (const YawPose& slide : roomSlides(leader, room, refiner, o))
    out.push_back({slide, false, false});
  return out;
}

SettledPoses settle(const std::vector<ScoredPose>& leaders,
                    const std::vector<Alternative>& alternatives,
                    const std::vector<Alternative>& runnerUpAlternatives,
                    const PoseRefiner& refiner, const RegistrationOptions& o) {
  const ScoredPose& leader = leaders.front();
  std::vector<std::function<ScoredPose()>> tasks;
  std::vector<char> mayWin;  // not vector<bool>: its elements swap
  tasks.emplace_back([&] { return refiner.polish(leader); });
  mayWin.push_back(1);
  for (const Alternative& alternative : alternatives) {
    tasks.emplace_back([&] { return refiner.refine(leader.workspace, alternative.start); });
    mayWin.push_back(alternative.mayWin ? 1 : 0);
  }
  if (leaders.size() > 1) {
    const ScoredPose& second = leaders[1];
    tasks.emplace_back([&] { return second; });
    mayWin.push_back(1);
    for (const Alternative& alternative : runnerUpAlternatives) {
      tasks.emplace_back([&] { return refiner.refine(second.workspace, alternative.start); });
      mayWin.push_back(alternative.mayWin ? 1 : 0);
    }
  }
  std::vector<ScoredPose> outcomes(tasks.size());
  tbb::parallel_for(std::size_t(0), tasks.size(), [&](std::size_t i) { outcomes[i] = tasks[i](); });

  // Any pose may prove the better one once refined: RANSAC's other pose, a turn of a leader
  // that was itself a symmetric mistake, or the second room turned. The winner is polished.
  std::size_t winner = 0;
  for (std::size_t i = 1; i < outcomes.size(); ++i)
    if (mayWin[i] != 0 && outcomes[i].score > outcomes[winner].score) winner = i;
  if (winner != 0) {
    outcomes[winner] = refiner.polish(outcomes[winner]);
    std::swap(outcomes[0], outcomes[winner]);
    std::swap(mayWin[0], mayWin[winner]);
  }
  return settledFrom(outcomes, mayWin, refiner, o);
}

SettledPoses settledFrom(const std::vector<ScoredPose>& outcomes, const std::vector<char>& mayWin,
                         const PoseRefiner& refiner, const RegistrationOptions& o) {
  SettledPoses out;
  out.best = outcomes[0];
  // The runner-up: the best distinct pose (a pose at the winner's place, as in two workspaces
  // that overlap, is the same answer).
  for (std::size_t i = 1; i < outcomes.size(); ++i) {
    if (!distinctPoses(out.best.pose, outcomes[i].pose, o.distinctPose, refiner.sensor()) ||
        outcomes[i].score <= out.runnerUp.score)
      continue;
    out.runnerUp = outcomes[i];
    out.runnerUpApartM = (transformPoint(out.best.pose, refiner.sensor()) -
                          transformPoint(outcomes[i].pose, refiner.sensor()))
                             .norm();
    // Another place of a long room out of the sensor's sight of this one.
    out.runnerUpElsewhere = mayWin[i] == 0 && out.runnerUpApartM >= o.slideMinApartM;
    out.runnerUpKind = outcomes[i].workspace == out.best.workspace ? RunnerUpKind::SameRoom
                                                                   : RunnerUpKind::OtherRoom;
  }
  if (out.runnerUpKind != RunnerUpKind::None)
    out.evidence = refiner.exclusive(out.best, out.runnerUp);
  return out;
}

}  // namespace plumb
