#include "headset/registration/Registration.h"

#include <chrono>
#include <cmath>
#include <string>

#include "headset/common/Error.h"
#include "headset/registration/PriorSearch.h"
#include "headset/registration/RefinementStages.h"
#include "headset/registration/SearchStages.h"
#include "headset/registration/WorkspaceIndex.h"

namespace plumb {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Ends stage `name` of `result`: the time since `start`, the work since `work` (which moves on
/// to now).
void addStage(RegistrationResult& result, const char* name, Clock::time_point start,
              WorkTally& work) {
  const WorkTally now = workSoFar();
  result.stages.push_back({name, secondsSince(start), now - work});
  work = now;
}

/// The result's pose, scores and runner-up from the settled poses.
void describe(const SettledPoses& settled, const Pack& pack, const PreparedScan& scan,
              RegistrationResult& result) {
  const ScoredPose& best = settled.best;
  result.workspace = best.workspace;
  result.workspaceName = pack.workspaces[std::size_t(best.workspace)].name;
  result.T_bim_from_world = bimFromWorld(best.pose, pack.origin, scan.scanFromWorld);
  result.fitness = best.fitness;
  result.inlierRmse = best.rmse;
  result.score = best.score;
  result.coverage = best.coverage;
  result.runnerUpKind = settled.runnerUpKind;
  result.runnerUpWorkspace = settled.runnerUp.workspace;
  result.runnerUpFitness = settled.runnerUp.fitness;
  result.runnerUpScore = settled.runnerUp.score;
  result.bestOnlyShare = settled.evidence.firstOnly;
  result.runnerUpOnlyShare = settled.evidence.secondOnly;
}

/// When the best room has twins the prior allows, the answer is theirs to choose: every one with
/// its pose, the best first.
void nameTwins(const std::vector<TwinPair>& pairs, const Pack& pack, const PreparedScan& scan,
               const Eigen::Matrix4f& bestPose, const RegistrationOptions& o,
               RegistrationResult& result) {
  std::vector<TwinAnswer> answers{
      {result.workspace, result.workspaceName, result.T_bim_from_world}};
  for (const Twin& t : twinsOf(pairs, result.workspace)) {
    if (!o.prior.allows(t.workspace)) continue;
    answers.push_back({t.workspace, pack.workspaces[std::size_t(t.workspace)].name,
                       bimFromWorld(t.fromThis * bestPose, pack.origin, scan.scanFromWorld)});
  }
  if (answers.size() < 2) return;
  for (const TwinAnswer& a : answers) {
    if (a.workspace != o.prior.near) continue;
    // The user said which twin: that one, unless the room itself is symmetric.
    result.workspace = a.workspace;
    result.workspaceName = a.workspaceName;
    result.T_bim_from_world = a.T_bim_from_world;
    if (result.refusal != RegistrationRefusal::SameRoomAlternative) {
      result.status = RegistrationStatus::Registered;
      result.refusal = RegistrationRefusal::None;
      result.reason.clear();
    }
    result.twins = std::move(answers);
    return;
  }
  result.status = RegistrationStatus::Ambiguous;
  result.refusal = RegistrationRefusal::TwinRooms;
  std::string names;
  for (std::size_t k = 0; k < answers.size(); ++k)
    names += (k == 0 ? "" : k + 1 == answers.size() ? " or " : ", ") + answers[k].workspaceName;
  result.reason = std::string(registrationRefusalText(result.refusal)) + ": " + names +
                  "; say which (--near or --workspace) or scan a marker";
  result.twins = std::move(answers);
}

/// When the runner-up is the same view elsewhere in the winner's room (a corridor alike along
/// its length), where it is and what to do.
std::string elsewhereGuidance(const SettledPoses& settled, const Pack& pack,
                              const RegistrationOptions& o) {
  if (settled.runnerUpKind != RunnerUpKind::SameRoom ||
      settled.runnerUpApartM < o.slideSeparation.translationM)
    return {};
  const std::string& room = pack.workspaces[std::size_t(settled.best.workspace)].name;
  return "the same view is seen " + std::to_string(int(std::lround(settled.runnerUpApartM))) +
         " m away in " + room + ": scan towards something only this place has (a door, a " +
         "junction, the end of the room)";
}

/// What the wearer can do about a refusal: scan the corners when the scan cannot fix a pose
/// in plan, and look where the capture has not.
std::string refusalGuidance(const PreparedScan& scan, const RegistrationOptions& o) {
  std::string out = structureGuidance(scan.structure, o.structureGuidanceBelow);
  if (!out.empty() && !scan.captureGuidance.empty()) out += "; ";
  return out + scan.captureGuidance;
}

/// The status of the settled poses (decideStatus), the best's firmness measured by `refiner`.
void decide(const SettledPoses& settled, const PreparedScan& scan, const PoseRefiner& refiner,
            const RegistrationOptions& o, RegistrationResult& result) {
  result.firmness = refiner.firmness(settled.best);
  const Decision decision = decideStatus(
      {settled.best.fitness, settled.best.score, scan.structure.weakestShare, result.firmness},
      {settled.runnerUp.score, settled.runnerUpKind, settled.evidence.firstOnly,
       settled.evidence.secondOnly, settled.runnerUpElsewhere},
      o);
  result.status = decision.status;
  result.margin = decision.margin;
  result.refusal = decision.refusal;
  result.reason = registrationRefusalText(decision.refusal);
}

/// A refusal's guidance, joined to its reason.
void explainRefusal(const SettledPoses& settled, const Pack& pack, const PreparedScan& scan,
                    const RegistrationOptions& o, RegistrationResult& result) {
  if (result.status == RegistrationStatus::Registered) return;
  result.guidance = elsewhereGuidance(settled, pack, o);
  const std::string more = refusalGuidance(scan, o);
  if (!result.guidance.empty() && !more.empty()) result.guidance += "; ";
  result.guidance += more;
  if (!result.guidance.empty()) result.reason += "; " + result.guidance;
}

std::string centimetresText(double metres) {
  return std::to_string(int(std::lround(metres * 100.0))) + " cm";
}

void refuse(RegistrationResult& result, RegistrationRefusal refusal) {
  result.status = RegistrationStatus::Failed;
  result.refusal = refusal;
  result.reason = registrationRefusalText(refusal);
}

}  // namespace

PackLoad registrationPackLoad(const RegistrationOptions& options) {
  PackLoad load;
  load.baseLevel = false;
  load.elements = false;
  load.coarseFeatures = usesCoarseDescriptors(options);
  return load;
}

RegistrationModel::RegistrationModel(const Pack& pack, const RegistrationOptions& options,
                                     const PackFile* file)
    : pack_(pack), file_(file) {
  const auto start = Clock::now();
  workspaces_ = buildWorkspaceIndices(pack, options);
  baseCache_ = std::make_unique<WorkspaceBaseCache>();
  const auto twinStart = Clock::now();
  if (!workspaces_.empty())
    twins_ =
        findTwins(workspaces_, float(pack.parameters.fineM), float(pack.parameters.baseM), options);
  twinSeconds_ = secondsSince(twinStart);
  buildSeconds_ = secondsSince(start);
}

RegistrationModel::~RegistrationModel() = default;

RegistrationResult RegistrationModel::registerScan(const PreparedScan& scan,
                                                   const RegistrationOptions& o,
                                                   const Progress& progress) const {
  RegistrationResult result;
  const auto start = Clock::now();
  WorkTally work = workSoFar();
  if (workspaces_.empty() || scan.coarse.points.empty()) {
    refuse(result, RegistrationRefusal::EmptyInput);
    return result;
  }
  if (o.prior.pose) return registerNearPrior(scan, o, progress);
  if (!scan.fine.points.empty() && scan.fine.fpfh.empty())
    throw Error(ErrorCode::InvalidArgument, {},
                "the scan was prepared for a search near a pose prior: it has no descriptors");
  progress.update("coarse search", 0.0);
  const SearchInput input = prepareSearch(scan, workspaces_, o);
  const CoarseStageResult coarse = coarseStage(scan, input, workspaces_, o);
  addStage(result, "coarse", start, work);

  progress.update("precision search", 0.0);
  const auto fineStart = Clock::now();
  const PrecisionStageResult precision =
      precisionStage(scan, input, workspaces_, coarse, float(pack_.parameters.fineM), o);
  addStage(result, "fine", fineStart, work);
  result.candidates = precision.candidates;

  progress.update("refining", 0.0);
  const auto icpStart = Clock::now();
  if (precision.candidates.front().fineFitness <= 0) {
    refuse(result, RegistrationRefusal::NoWorkspaceMatched);
    addStage(result, "icp", icpStart, work);
    result.totalSeconds = secondsSince(start);
    return result;
  }
  PoseRefiner refiner(pack_, file_, workspaces_, scan, input.sensor, o, baseCache_.get());
  const std::vector<ScoredPose> leaders = refineLeaders(precision, refiner, o);
  // The other places of a long room rival the leader only: they make an answer ambiguous.
  const auto alternativesOf = [&](const ScoredPose& p, bool withSlides) {
    const auto w = std::size_t(p.workspace);
    return sameRoomAlternatives(p, precision.poses[w], pack_.workspaces[w], refiner, o, withSlides);
  };
  const std::vector<Alternative> alternatives = alternativesOf(leaders.front(), true);
  const std::vector<Alternative> runnerUpAlternatives =
      leaders.size() > 1 ? alternativesOf(leaders[1], false) : std::vector<Alternative>{};
  const SettledPoses settled = settle(leaders, alternatives, runnerUpAlternatives, refiner, o);
  addStage(result, "icp", icpStart, work);

  describe(settled, pack_, scan, result);
  decide(settled, scan, refiner, o, result);
  if (result.status != RegistrationStatus::Failed)
    nameTwins(twins_, pack_, scan, settled.best.pose, o, result);
  explainRefusal(settled, pack_, scan, o, result);
  result.totalSeconds = secondsSince(start);
  return result;
}

RegistrationResult RegistrationModel::registerNearPrior(const PreparedScan& scan,
                                                        const RegistrationOptions& o,
                                                        const Progress& progress) const {
  RegistrationResult result;
  result.searchedNearPrior = true;
  const auto start = Clock::now();
  WorkTally work = workSoFar();
  progress.update("search near the expected pose", 0.0);
  const PosePrior& prior = *o.prior.pose;
  const Eigen::Matrix4f expected =
      packFromScan(prior.T_bim_from_world, pack_.origin, scan.scanFromWorld);
  // The scan frame's origin is where the headset was (RegistrationFrames.h).
  PoseRefiner refiner(pack_, file_, workspaces_, scan, Vec3f::Zero(), o, baseCache_.get());
  const PriorSearchResult found = searchNearPrior(expected, pack_, refiner, o);
  addStage(result, "near prior", start, work);
  if (found.workspaces.empty()) {
    refuse(result, RegistrationRefusal::NoRoomNearPrior);
    result.reason += "; register without it (tracking may have jumped)";
    result.totalSeconds = secondsSince(start);
    return result;
  }
  describe(found.settled, pack_, scan, result);
  result.priorMovedM = found.movedM;
  result.priorTurnedDeg = found.turnedDeg;
  decide(found.settled, scan, refiner, o, result);
  // A pose found beyond what the prior allows (ICP pulled by a surface built elsewhere, or
  // tracking that jumped) is not an answer to this prior.
  if (result.status != RegistrationStatus::Failed &&
      (found.movedM > prior.radiusM + o.priorStepM || found.turnedDeg > prior.headingDeg + 1.0f)) {
    refuse(result, RegistrationRefusal::PriorDisagrees);
    result.reason += " (" + centimetresText(found.movedM) + " and " +
                     std::to_string(int(std::lround(found.turnedDeg))) + " degrees from it)";
  }
  // Refused for the prior, the prior is what to act on (not the capture).
  if (result.refusal != RegistrationRefusal::PriorDisagrees)
    explainRefusal(found.settled, pack_, scan, o, result);
  if (result.refusal == RegistrationRefusal::ExplainsTooLittle ||
      result.refusal == RegistrationRefusal::PriorDisagrees)
    result.reason += "; if tracking was lost or jumped, register without the expected pose";
  result.totalSeconds = secondsSince(start);
  return result;
}

}  // namespace plumb
