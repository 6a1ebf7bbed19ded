#pragma once
// What registration answers: the status and why, the pose, its scores, the runner-up, every
// candidate workspace and the time of each stage.

#include <string>
#include <vector>

#include "headset/common/WorkCount.h"
#include "headset/geometry/PointCloud.h"
#include "headset/registration/Decision.h"

namespace plumb {

/// One candidate workspace after the searches.
struct RegistrationCandidate {
  int workspace = -1;
  double coarseFitness = 0;
  double fineFitness = -1;  ///< -1 when the candidate did not reach the precision stage.
  double fineCoverage = 0;  ///< Share of the room near the headset that the scan shows.
  double fineScore = 0;     ///< Harmonic mean of the two: the precision stage's ranking.
};

struct RegistrationStage {
  std::string name;
  double seconds = 0;
  WorkTally work;  ///< What it did (WorkCount.h): the cost on a device is this, not seconds.
};

/// One of the rooms a scan of twin rooms fits, with the pose it would have there.
struct TwinAnswer {
  int workspace = -1;
  std::string workspaceName;
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
};

struct RegistrationResult {
  RegistrationStatus status = RegistrationStatus::Failed;
  int workspace = -1;
  std::string workspaceName;
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  double fitness = 0;     ///< Share of base scan points within inlierFactor x base of the model.
  double inlierRmse = 0;  ///< Metres, over those points.
  /// Share of the model visible from the headset (within coverageGateM, facing it, not hidden
  /// behind other surfaces) that the scan shows.
  double coverage = 0;
  /// PoseRefiner::firmness: how much of the scan's tight fit is lost with the pose moved 10 cm
  /// or turned 2 degrees (the least over the directions tried).
  double firmness = 0;
  /// Harmonic mean of the tight fitness (within the last ICP radius) and the coverage: what
  /// decides between candidates.
  double score = 0;
  double margin = 0;  ///< (score - runner-up score) / score.
  double runnerUpScore = 0;
  RunnerUpKind runnerUpKind = RunnerUpKind::None;
  int runnerUpWorkspace = -1;
  double runnerUpFitness = 0;
  /// Shares of the scan on this pose's model and not on the runner-up's, and the reverse.
  double bestOnlyShare = 0;
  double runnerUpOnlyShare = 0;
  RegistrationRefusal refusal = RegistrationRefusal::None;  ///< Why not `registered`.
  /// registrationRefusalText(refusal), and when refused with a capture that misses part of
  /// the room, what to do about it (guidance).
  std::string reason;
  /// When refused: where else the same view is seen (a corridor alike along its length), scan
  /// the corners (too little structure, ScanStructure.h) and the scan's captureGuidance; empty
  /// otherwise.
  std::string guidance;
  /// With refusal TwinRooms: the best room and each of its twins the prior allows, best first.
  std::vector<TwinAnswer> twins;
  /// With a pose prior, the search was local (PriorSearch.h), and: how far the pose found puts
  /// the headset from the expected place, and how far it turns it (what tracking drifted
  /// since the prior's pose).
  bool searchedNearPrior = false;
  double priorMovedM = 0;
  double priorTurnedDeg = 0;
  std::vector<RegistrationCandidate> candidates;  ///< Best first.
  std::vector<RegistrationStage> stages;
  double totalSeconds = 0;
};

}  // namespace plumb
