#pragma once
// Which room of the pack the headset stands in, and its pose (METHOD.md sections 3 to 5):
// edge-aware scan features, a coarse RANSAC stage over every workspace at the coarse level, a
// precision stage on the best candidates at the fine level, then multi-scale point-to-plane ICP
// at the base level. The result says `registered` only when the pose fits well and no other
// room, and no other pose in the same room (a symmetry, a featureless corridor), fits nearly as
// well; otherwise `ambiguous` or `failed`, never a confident guess.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "headset/common/Progress.h"
#include "headset/pack/Pack.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/FeatureCloud.h"

namespace plumb {

struct RegistrationOptions {
  int coarseIterations = 10000;       ///< RANSAC iterations per workspace, coarse stage.
  int fineIterations = 100000;        ///< RANSAC iterations per candidate, precision stage.
  int fineCandidates = 10;            ///< Workspaces passed from the coarse to the fine stage.
  int refinedCandidates = 2;          ///< Leading workspaces refined by ICP and scored.
  bool coarseStage = true;            ///< false: the precision stage runs on every workspace.
  bool edgeAware = true;              ///< Correspondences only from points with c > edgeTau.
  float featureSearchEpsilon = 0.0f;  ///< Approximate feature search (0: exact).
  int featureDimensions = 8;  ///< Principal axes the fine feature index searches (0: all 33).
  int featureRerank = 4;      ///< Projected candidates re-ranked by the full 33-bin distance.
  /// Coarse stage on fine descriptors of coarse-spaced keypoints (false: the coarse level's own
  /// descriptors, as the reference method).
  bool coarseFromFineFeatures = true;
  /// RANSAC's leading distinct hypotheses per workspace that are judged by cloud fitness, in
  /// the coarse and the precision stage (see verifyHypotheses). On 200 apartment sweeps (seeds
  /// 42 and 7) this lifts success from 94 and 90 % to 97 and 93 %, with no sweep confidently
  /// wrong (one was before), at about the same time.
  int coarseVerified = 8;
  int fineVerified = 16;
  /// Scan points of each stage's level that judge them: 100 register the 200 sweeps as 200 do,
  /// with 6 % fewer instructions.
  int verifyPoints = 100;
  int coarseKeypoints = 250;  ///< At most this many scan keypoints in the coarse stage.
  float edgeTau = 0.075f;
  float inlierFactor = 1.5f;  ///< RANSAC and fitness inlier distance, x level voxel.
  std::vector<float> icpRadiusFactors = {3.0f, 3.0f, 1.2f, 0.5f};  ///< x base voxel.
  int icpIterationsPerPhase = 8;
  double icpConvergence = 5e-4;  ///< An ICP phase stops when its update (rad + m) is smaller.
  /// Scan points used to refine each candidate, and base scan points of the winner's final
  /// narrow phases. On 200 apartment sweeps (seeds 42 and 7) 1200 and 4000 register as often
  /// and as accurately as 2000 and 10000 (median 0.55-0.58 cm, p95 0.93-0.97 cm) with ICP a
  /// third shorter.
  int icpSourcePoints = 1200;
  int polishSourcePoints = 4000;
  int polishIterationsPerPhase = 6;
  int scoreSourcePoints = 8000;   ///< Base scan points used for fitness.
  int screenSourcePoints = 2000;  ///< Fine scan points that screen same-room alternatives.
  double minFitness = 0.25;       ///< Below: failed.
  /// Below: failed. Calibrated on 50 simulated apartment sweeps (seed 7): every correct pose
  /// scored 0.606 or more, every wrong one 0.585 or less.
  double minScore = 0.6;
  /// Relative score lead over the runner-up; below: ambiguous. A symmetric room's turned pose
  /// scores within 3 % of the true one; near-identical lab rooms differ by 8 %.
  double minMargin = 0.1;
  float coverageGateM = 3.5f;  ///< Model points this close (horizontally) should be seen.
  int coverageSamples = 1000;  ///< Model points tested for visibility and coverage.
  std::uint64_t seed = 1;
};

/// A scan made ready for registration: levelled (Z up) and described at the pack's levels.
struct PreparedScan {
  FeatureCloud base, fine, coarse;  ///< In the levelled scan frame (see levelFromWorld).
  std::size_t inputPoints = 0;
  double seconds = 0;
};

/// The rotation taking a WinRT world frame (Y up) to a Z-up frame: (x, y, z) -> (x, -z, y).
Eigen::Matrix4f levelFromWorld();

/// The pose registration works in (levelled scan -> pack frame, relative to the pack's
/// origin) from T_bim_from_world, and back.
Eigen::Matrix4f packFromLevelled(const Eigen::Matrix4d& T_bim_from_world, const Vec3d& packOrigin);
Eigen::Matrix4d bimFromWorld(const Eigen::Matrix4f& packFromLevelled, const Vec3d& packOrigin);

/// `points` and `viewpoints` (the sensor position that saw each point) in the headset's world
/// frame. The coarse level gets descriptors only when `options` uses them (the reference coarse
/// stage); otherwise it serves for scoring alone.
PreparedScan prepareScan(const std::vector<Vec3f>& points, const std::vector<Vec3f>& viewpoints,
                         const PackParameters& parameters, const RegistrationOptions& options = {});

enum class RegistrationStatus { Registered, Ambiguous, Failed };
const char* registrationStatusName(RegistrationStatus status);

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
  /// Harmonic mean of the tight fitness (within the last ICP radius) and the coverage: what
  /// decides between candidates.
  double score = 0;
  double margin = 0;  ///< (score - runner-up score) / score.
  double runnerUpScore = 0;
  std::string runnerUpKind;  ///< "other room", "same room" or "" when there was none.
  int runnerUpWorkspace = -1;
  double runnerUpFitness = 0;
  std::string reason;                             ///< Why the status is not `registered`.
  std::vector<RegistrationCandidate> candidates;  ///< Best first.
  std::vector<RegistrationStage> stages;
  double totalSeconds = 0;
};

/// True when `options` run the reference coarse stage on the coarse level's own descriptors
/// (otherwise the coarse stage uses fine descriptors and the coarse level only for scoring).
bool usesCoarseDescriptors(const RegistrationOptions& options);

/// The scan points that seek correspondences: with `options.edgeAware` the edge points
/// (surface variation above edgeTau) when there are at least 16, otherwise every point.
std::vector<std::uint32_t> correspondenceSources(const FeatureCloud& cloud,
                                                 const RegistrationOptions& options);

/// What of a pack registration keeps in memory: the fine and coarse points and the fine
/// descriptors (the coarse ones only for the reference coarse stage); base levels are read on
/// demand and per-point elements are not needed.
PackLoad registrationPackLoad(const RegistrationOptions& options);

/// The distances a pose is scored with, for a base voxel: `fit` (inlierFactor x base) for
/// the fitness, `tight` (the last ICP radius) for the tight fitness and the coverage.
struct ScoreDistances {
  float fit = 0;
  float tight = 0;
};
ScoreDistances scoreDistances(const RegistrationOptions& options, float baseM);

/// The model side, built once when a pack is loaded: feature indices and search grids per
/// workspace. The pack (and `file`) must outlive it.
///
/// The coarse and fine levels must be in memory. A workspace's base level may be left out of
/// memory when `file` is given: it is then read from the file when that workspace is refined,
/// which keeps a headset's memory to the features plus a few rooms' dense points.
class RegistrationModel {
 public:
  RegistrationModel(const Pack& pack, const RegistrationOptions& options,
                    const PackFile* file = nullptr);
  ~RegistrationModel();
  const Pack& pack() const { return pack_; }
  double buildSeconds() const { return buildSeconds_; }

  RegistrationResult registerScan(const PreparedScan& scan, const RegistrationOptions& options,
                                  const Progress& progress = {}) const;

  struct Workspace;

 private:
  struct BaseLevel;
  std::unique_ptr<BaseLevel> baseLevel(std::size_t workspace, float gridCellM) const;

  const Pack& pack_;
  const PackFile* file_;
  std::vector<std::unique_ptr<Workspace>> workspaces_;
  double buildSeconds_ = 0;
};

}  // namespace plumb
