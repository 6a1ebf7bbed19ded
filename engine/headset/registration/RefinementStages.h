#pragma once
// Registration's stages after the searches (METHOD.md section 5): the leading workspaces
// refined by ICP, the other poses worth a look in the leader's room, and the polish that
// settles the winner and its runner-up. Internal to registration; RegistrationModel::
// registerScan runs them after SearchStages.

#include <vector>

#include "headset/pack/Pack.h"
#include "headset/registration/Decision.h"
#include "headset/registration/PoseRefiner.h"
#include "headset/registration/SearchStages.h"

namespace plumb {

/// The first options.refinedCandidates candidates that found a pose, their base levels loaded
/// and each refined from its precision-stage pose, side by side; best score first.
std::vector<ScoredPose> refineLeaders(const PrecisionStageResult& precision, PoseRefiner& refiner,
                                      const RegistrationOptions& options);

/// A start for ICP in the leader's room.
struct Alternative {
  YawPose start;
  bool fromRansac = false;  ///< RANSAC's best distinct pose (always refined).
  /// False for another place of a long room (RoomSlides.h): it may make the answer ambiguous
  /// but never wins, since in a building that is one workspace of rooms alike such a place
  /// outscored the truth more often than it found it.
  bool mayWin = true;
};

/// The other poses worth a look in the leader's room, so that a room that looks the same
/// turned (an empty rectangle, a square hall) cannot come out confident: RANSAC's best
/// distinct pose there (first, when there is one), and the leader and that pose turned about
/// the room's centre by half a turn, and by quarter turns in a room whose sides are within
/// options.quarterTurnAspect of each other. A turned start is kept only when it explains at
/// least options.alternativeScreenShare of what the leader explains (PoseRefiner::screen).
/// Then, `withSlides`, the other places of a long room (roomSlides), which only rival the
/// winner.
std::vector<Alternative> sameRoomAlternatives(const ScoredPose& leader, const StagePose& ransac,
                                              const PackWorkspace& room, const PoseRefiner& refiner,
                                              const RegistrationOptions& options, bool withSlides);

struct SettledPoses {
  ScoredPose best;
  ScoredPose runnerUp;  ///< workspace -1 and score 0 when there is none.
  RunnerUpKind runnerUpKind = RunnerUpKind::None;
  float runnerUpApartM = 0;  ///< How far apart the two put the headset (0 without one).
  /// The runner-up is another place of a long room, options.slideMinApartM or more away.
  bool runnerUpElsewhere = false;
  /// What the best explains that the runner-up does not, and the reverse (zero without one).
  ExclusiveSupport evidence;
};

/// Side by side: the polish of the leader (leaders.front()) and the refinement of its
/// `alternatives`, and the second leader with its own `runnerUpAlternatives` refined (the
/// second room turned: when two rooms are alike, the second's first pose may be a turned
/// mistake, and the ambiguity must be judged against its true one). Whichever scores best
/// wins, and is polished. The runner-up is the best of the others distinct from the winner
/// (options.distinctPose): a pose at the winner's place (workspaces that overlap) is the
/// same answer.
SettledPoses settle(const std::vector<ScoredPose>& leaders,
                    const std::vector<Alternative>& alternatives,
                    const std::vector<Alternative>& runnerUpAlternatives,
                    const PoseRefiner& refiner, const RegistrationOptions& options);

/// Refined and scored poses settled, the first being the best (polished): the runner-up is the
/// best of the others distinct from it, `mayWin[i]` 0 marking another place of a long room.
SettledPoses settledFrom(const std::vector<ScoredPose>& outcomes, const std::vector<char>& mayWin,
                         const PoseRefiner& refiner, const RegistrationOptions& options);

}  // namespace plumb
