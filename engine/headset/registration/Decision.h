#pragma once
// The decision at the end of registration: given how well the best pose explains the scan and
// how close the best alternative comes, is the pose `registered`, `ambiguous` or `failed`, and
// why. A pure function of its inputs, so that every threshold's effect can be tested alone.

#include "headset/registration/RegistrationOptions.h"

namespace plumb {

enum class RegistrationStatus { Registered, Ambiguous, Failed };
const char* registrationStatusName(RegistrationStatus status);

/// Where the runner-up came from.
enum class RunnerUpKind {
  None,       ///< No alternative was found.
  OtherRoom,  ///< The best pose in another workspace.
  SameRoom,   ///< A distinct pose in the winner's workspace (a symmetry, a featureless corridor).
};
/// "", "other room" or "same room" (the names the session log and the bench write).
const char* runnerUpKindName(RunnerUpKind kind);

/// Why a registration is not `registered` (None when it is).
enum class RegistrationRefusal {
  None,
  EmptyInput,            ///< The scan or the pack has no points.
  NoWorkspaceMatched,    ///< No workspace's precision stage found a pose.
  ExplainsTooLittle,     ///< The best pose's fitness or score is below its threshold.
  SameRoomAlternative,   ///< A distinct pose in the same room scores nearly as well.
  OtherRoomAlternative,  ///< Another room scores nearly as well.
  TwinRooms,             ///< The room has a twin (Twins.h): the answer names them all.
  TooLittleStructure,    ///< The surfaces seen cannot fix the pose in plan (ScanStructure.h).
  NoRoomNearPrior,       ///< No workspace the prior allows is near the expected place.
  PriorDisagrees,        ///< The scan fits the model only beyond the prior's reach.
  PoseNotFixed,          ///< The pose moved a little fits as well (PoseRefiner::firmness).
};
/// The refusal in plain English, for logs and the JSON report ("" for None).
const char* registrationRefusalText(RegistrationRefusal refusal);

/// What the decision knows of the best pose.
struct DecisionBest {
  double fitness = 0;  ///< Share of scan points on the model (RegistrationResult::fitness).
  double score = 0;    ///< Two-sided score (RegistrationResult::score).
  /// The scan's PlanStructure::weakestShare: 0.5 for walls all round, 0 for one direction.
  double planStructure = 0.5;
  /// PoseRefiner::firmness of the pose: how much of the scan's walls leave the surfaces when
  /// the pose is moved or turned a little (1: all of it; 0: a slide the scan does not notice).
  double firmness = 1.0;
};

/// What the decision knows of the runner-up: score 0 and kind None when there is none.
struct DecisionRunnerUp {
  double score = 0;
  RunnerUpKind kind = RunnerUpKind::None;
  /// Shares of the scan on the best pose's model and not on the runner-up's (bestOnly), and
  /// the reverse (ExclusiveSupport): where the two disagree.
  double bestOnly = 0;
  double runnerUpOnly = 0;
  /// Another place of a long room (RoomSlides.h): it could not win, so within the margin the
  /// answer is ambiguous whatever the disagreement says.
  bool elsewhere = false;
};

struct Decision {
  RegistrationStatus status = RegistrationStatus::Failed;
  RegistrationRefusal refusal = RegistrationRefusal::None;
  double margin = 0;  ///< (best score - runner-up score) / best score; 0 when the best is 0.
};

/// True when the scan's disagreement between the two poses favours the best one clearly: it
/// explains at least options.minExclusiveShare of the scan that the runner-up does not, and
/// the runner-up explains at most options.maxExclusiveRatio of that the best one does not.
bool disagreementFavoursBest(const DecisionRunnerUp& runnerUp, const RegistrationOptions& options);

/// Failed when the best pose's score is 0, its fitness below options.minFitness or its score
/// below options.minScore, or when the scan's plan structure is below options.minPlanStructure;
/// otherwise ambiguous when the margin is below options.minMargin and the runner-up is elsewhere
/// in the room or the disagreement does not favour the best pose; otherwise registered.
Decision decideStatus(const DecisionBest& best, const DecisionRunnerUp& runnerUp,
                      const RegistrationOptions& options);

}  // namespace plumb
