#pragma once
// Every parameter of registration, with its default and where the default comes from. The
// stages (Registration.h) take them from here; nothing is buried in the code.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "headset/registration/ElementOutliers.h"
#include "headset/registration/PoseSeparation.h"
#include "headset/registration/Scoring.h"

namespace plumb {

/// Where the headset is expected to be: the last registered pose moved by the headset's
/// tracking since (a walk), a marker, a pose set by hand. The truth is taken to be within
/// radiusM of the headset's place it gives and headingDeg of its heading.
struct PosePrior {
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  /// 0.5 m: 40 m of a walk at the 1.27 % drift of tracking without world locking
  /// (FIELD-FACTS.md), where re-anchoring is advised. 5 degrees: no public figure; at 3.5 m
  /// (the range gate) it moves a wall 31 cm, beyond ICP's widest radius.
  float radiusM = 0.5f;
  float headingDeg = 5.0f;
};

/// What is known of the capture before it is registered: the workspaces it may have been taken
/// in (the user names the room; later: a marker, a walk's storey), searched alone, the room
/// the user is near (the last registered room, one picked in Studio), which decides between
/// twin rooms, and the pose expected, which turns the search into a local one (PriorSearch.h).
struct RegistrationPrior {
  std::vector<int> workspaces;  ///< Empty: any workspace.
  int near = -1;                ///< Among twins, this one (-1: none).
  std::optional<PosePrior> pose;
  RegistrationPrior();
  bool allows(int workspace) const;
};

struct RegistrationOptions {
  RegistrationPrior prior;

  // --- Scan features and correspondences --------------------------------------------------
  /// Correspondences only from points with c > edgeTau (every point when fewer than
  /// minEdgePoints pass).
  bool edgeAware = true;
  float edgeTau = 0.075f;
  /// Fewer edge points than this: every point seeks correspondences (a scan of bare walls).
  int minEdgePoints = 16;
  float featureSearchEpsilon = 0.0f;  ///< Approximate feature search (0: exact).
  int featureDimensions = 8;  ///< Principal axes the fine feature index searches (0: all 33).
  int featureRerank = 4;      ///< Projected candidates re-ranked by the full 33-bin distance.

  // --- Coarse stage: every workspace ------------------------------------------------------
  bool coarseStage = true;       ///< false: the precision stage runs on every workspace.
  int coarseIterations = 10000;  ///< RANSAC iterations per workspace.
  /// Coarse stage on fine descriptors of coarse-spaced keypoints (false: the coarse level's own
  /// descriptors, as the reference method).
  bool coarseFromFineFeatures = true;
  int coarseKeypoints = 250;  ///< At most this many scan keypoints (at least 16).
  /// RANSAC's leading distinct hypotheses per workspace that are judged by cloud fitness, in
  /// the coarse and the precision stage (see verifyHypotheses). On 200 apartment sweeps (seeds
  /// 42 and 7) this lifts success from 94 and 90 % to 97 and 93 %, with no sweep confidently
  /// wrong (one was before), at about the same time.
  int coarseVerified = 8;
  int fineVerified = 16;
  /// Scan points of each stage's level that judge them: 100 register the 200 sweeps as 200 do,
  /// with 6 % fewer instructions.
  int verifyPoints = 100;
  float inlierFactor = 1.5f;  ///< RANSAC and fitness inlier distance, x level voxel.

  // --- Precision stage: the coarse stage's best workspaces --------------------------------
  int fineCandidates = 16;      ///< Workspaces passed from the coarse to the precision stage.
  int fineIterations = 100000;  ///< RANSAC iterations per candidate.
  /// Model points this close to the headset should be seen (horizontally in the precision
  /// stage's ranking, in 3D in the final score's visible coverage).
  float coverageGateM = 3.5f;

  // --- Refinement: multi-scale ICP of the leading workspaces ------------------------------
  int refinedCandidates = 2;  ///< Leading workspaces refined by ICP and scored.
  std::vector<float> icpRadiusFactors = {3.0f, 3.0f, 1.2f, 0.5f};  ///< x base voxel.
  /// Phases wider than this (x base voxel) pair with the fine model, the others with the base.
  float widePhaseFactor = 2.0f;
  int icpIterationsPerPhase = 8;
  double icpConvergence = 5e-4;  ///< An ICP phase stops when its update (rad + m) is smaller.
  /// Geman-McClure scale of the narrow ICP phases (against the base level), metres; 0: least
  /// squares. See IcpOptions::robustScaleM.
  float icpRobustScaleM = 0.0f;
  /// Scan points used to refine each candidate, and base scan points of the winner's final
  /// narrow phases. On 200 apartment sweeps (seeds 42 and 7) 1200 and 4000 register as often
  /// and as accurately as 2000 and 10000 (median 0.55-0.58 cm, p95 0.93-0.97 cm) with ICP a
  /// third shorter.
  int icpSourcePoints = 1200;
  int scoreSourcePoints = 8000;  ///< Base scan points used for fitness.
  int coverageSamples = 1000;    ///< Model points tested for visibility and coverage.
  /// The final score's coverage counts the model only in the directions the capture looked
  /// in (ViewedDirections: bins of viewedBinDeg holding viewedMinPoints base scan points), so
  /// a partial sweep or a wearer looking down is not refused for what they did not look at.
  bool coverageWhereLooked = true;
  double viewedBinDeg = 10.0;
  int viewedMinPoints = 3;
  /// The final score's coverage does not count a model surface hidden behind what the scan saw
  /// (ScanDepthMap: a scan point more than hiddenMarginM nearer along its sight line, in bins
  /// of depthBinDeg): clutter, people and walls built nearer hide the design, they do not
  /// refute the pose. 0: every visible model surface counts.
  float hiddenMarginM = 0.15f;
  double depthBinDeg = 1.0;

  // --- Search near a pose prior (PriorSearch.h) ---------------------------------------------
  /// Starts on a grid of this step around the prior's place (within its radius), turned by
  /// its heading either way: within ICP's widest radius of every place the prior allows.
  float priorStepM = 0.2f;
  /// Starts refined by ICP at most: the best screened, and the distinct others that explain
  /// alternativeScreenShare of what its refined pose explains (they could tie with it).
  int priorStarts = 6;

  // --- Same-room alternatives: symmetric turns and RANSAC's other pose --------------------
  /// Quarter turns are tried only in a room whose shorter side is at least this share of its
  /// longer one (otherwise the half turn alone).
  float quarterTurnAspect = 0.8f;
  int screenSourcePoints = 2000;  ///< Fine scan points that screen the turned alternatives.
  /// A turned alternative is refined only when it explains at least this share of what the
  /// leader explains within the widest ICP radius: below it, it cannot tie after ICP.
  double alternativeScreenShare = 0.5;
  /// Other places of a long room (RoomSlides.h): in rooms at least this long, the headset put
  /// at the room's probes every slideStepM, kept when the place explains slideScreenShare of
  /// what the leader explains (a quick screen of quickScreenPoints fine points), at most
  /// maxSlides, each slideSeparation from the others. Within the margin such a place
  /// slideMinApartM or more away (out of the sensor's sight of the leader's: twice
  /// coverageGateM) makes the answer ambiguous whatever the disagreement says.
  float slideMinRoomM = 8.0f;
  float slideMinApartM = 7.0f;
  float slideStepM = 1.0f;
  double slideScreenShare = 0.8;
  int maxSlides = 2;
  int quickScreenPoints = 400;
  PoseSeparation slideSeparation{1.0f, 0.5f};

  // --- Polish of the winner ---------------------------------------------------------------
  int polishSourcePoints = 4000;
  int polishIterationsPerPhase = 6;
  /// Elements built off their design set aside while polishing (ElementOutliers.h).
  ElementOutlierOptions polishOutliers;

  // --- Decision (decideStatus) ------------------------------------------------------------
  /// When two poses are distinct: for RANSAC's runner-up, the verified hypotheses and the
  /// same-room alternatives.
  PoseSeparation distinctPose;
  double minFitness = 0.25;  ///< Below: failed.
  /// The decision's thresholds were calibrated together by tools/decision-table.py on 48
  /// trials each (24 standard sweeps as designed, 24 mixed captures at mixed as-built sites,
  /// seed 42) of the apartment, duplex, AC90R1 and the DAE house, and tested on the lab, both
  /// FZK-Haus files, IfcOpenHouse, the sample project and example.ifc
  /// (tools/registration-across-buildings.sh; README: the calibration table).
  /// Below: failed. With points on the surface along its normal (SurfaceTolerance) correct
  /// poses score 0.9-0.99.
  double minScore = 0.9;
  /// Relative score lead over the runner-up; below: ambiguous, unless the disagreement below
  /// favours the best pose. A symmetric room's turned pose scores within 3 % of the true one.
  double minMargin = 0.1;
  /// Within that margin the pose is still registered when the scan's disagreement between
  /// the two poses favours it clearly (disagreementFavoursBest): it explains at least this
  /// share of the scan that the runner-up does not...
  double minExclusiveShare = 0.01;
  /// ...and the runner-up explains at most this ratio of that which the best does not (0.25
  /// until the as-built sites joined the calibration: at 0.25 a DAE-house sweep registered
  /// 14 cm off, its runner-up explaining 0.13 of what it did).
  double maxExclusiveRatio = 0.1;
  /// A scan whose plan structure (ScanStructure.h) is weaker than this fails: its walls run
  /// too few ways to fix the pose. 0 (off): the calibration found no level that refused more
  /// wrong answers than right ones on the training buildings.
  double minPlanStructure = 0.0;
  /// A pose whose firmness (PoseRefiner::firmness: the share of its tight fit lost when moved
  /// firmShiftM along any of 8 horizontal directions or turned firmTurnDeg about the headset,
  /// the least of those) is below this fails: a partial view of walls that run one way, a
  /// slide the scan does not notice. 0: off.
  double minFirmness = 0.0;
  float firmShiftM = 0.1f;    ///< Twice what a right pose may be off (5 cm)...
  float firmTurnDeg = 2.0f;   ///< ...and turned (1 degree).
  int firmnessPoints = 1000;  ///< Fine scan points on walls that measure it.
  /// A refused scan whose plan structure is weaker than this is told to scan the corners.
  double structureGuidanceBelow = 0.05;

  std::uint64_t seed = 1;
};

/// The distances a pose is scored with, for a base voxel: `fit` (inlierFactor x base) for
/// the fitness, `tight` (the last ICP radius) for the tight fitness and the coverage.
struct ScoreDistances {
  float fit = 0;
  float tight = 0;
  /// A scan point lies on the model surface when a model point is within the base voxel (the
  /// sampling spacing) and the tight distance of its plane (and a model point is shown by a
  /// scan point so placed).
  SurfaceTolerance onSurface;
};
ScoreDistances scoreDistances(const RegistrationOptions& options, float baseM);

}  // namespace plumb
