#pragma once
// Refines and scores poses of one scan in the pack's workspaces (METHOD.md section 5): the
// multi-scale ICP of a candidate, the polish of the winner, and the two-sided score that
// decides between them. Holds what is built once per registration: the scan's strided subsets
// and grid, and the dense base level of each workspace that is refined. Internal to
// registration.

#include <memory>
#include <optional>
#include <vector>

#include "headset/pack/PackReader.h"
#include "headset/registration/Icp.h"
#include "headset/registration/Ransac.h"
#include "headset/registration/RegistrationOptions.h"
#include "headset/registration/ScanPreparation.h"
#include "headset/registration/Scoring.h"
#include "headset/registration/WorkspaceIndex.h"

namespace plumb {

/// A pose of the scan in a workspace (scan frame -> pack frame) with its scores.
struct ScoredPose {
  int workspace = -1;
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
  double fitness = 0;       ///< Share of scan points within the fit distance of the model.
  double rmse = 0;          ///< Metres, over those points.
  double tightFitness = 0;  ///< Share within the tight distance (the last ICP radius).
  double coverage = 0;      ///< Share of the visible model near the headset that the scan shows.
  double score = 0;         ///< Harmonic mean of the tight fitness and the coverage.
};

class PoseRefiner {
 public:
  /// `pack`, `file`, `workspaces` and `scan` must outlive the refiner; `sensor` is the
  /// headset's place in the scan frame.
  /// `cache`, when given, keeps the workspaces' base levels for the next registration.
  PoseRefiner(const Pack& pack, const PackFile* file,
              const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
              const PreparedScan& scan, const Vec3f& sensor, const RegistrationOptions& options,
              WorkspaceBaseCache* cache = nullptr);
  ~PoseRefiner();

  /// Reads and grids workspace `w`'s base level; call before refining or scoring in it. Calls
  /// for different workspaces may run side by side.
  void loadBase(int w);

  /// Multi-scale ICP from `start`: the wide phases against the fine model, the narrow ones
  /// against the base model, from a strided subset of the fine scan; then scored.
  ScoredPose refine(int w, const YawPose& start) const;
  /// The wide phases alone (no base level needed), unscored.
  Eigen::Matrix4f alignWide(int w, const YawPose& start) const;
  /// The narrow phases again, from a larger subset of the base scan; then scored. Only the
  /// workspace and the pose of `pose` are read.
  ScoredPose polish(const ScoredPose& pose) const;
  /// The least share of `pose`'s tight fitness (of fine scan points on walls, against the
  /// base level) that it loses when moved options.firmShiftM along any of 8 horizontal
  /// directions or turned options.firmTurnDeg either way about the headset: how firmly the
  /// scan fixes it (0 when it does not notice a slide; the base level must be loaded).
  double firmness(const ScoredPose& pose) const;
  /// The two-sided score of `pose` in workspace `w`.
  ScoredPose score(int w, const Eigen::Matrix4f& pose) const;
  /// The same against `model`, a copy of `w`'s base level (elements moved as built).
  ScoredPose score(int w, const Eigen::Matrix4f& pose, const SurfaceCloud& model) const;
  /// What `a` explains of the scored subset of the base scan that `b` does not, and the
  /// reverse, within the fit distance (both workspaces loaded).
  ExclusiveSupport exclusive(const ScoredPose& a, const ScoredPose& b) const;
  /// Share of a subset of the fine scan within the widest ICP radius of `w`'s fine model: how
  /// much a start explains before ICP.
  double screen(int w, const Eigen::Matrix4f& pose) const;
  /// The same from fewer points (options.quickScreenPoints), for many starts.
  double quickScreen(int w, const Eigen::Matrix4f& pose) const;
  /// True when `q` (pack frame) lies on the fine surface of a workspace other than `w`,
  /// within the fine voxel and the tight distance of its plane.
  bool onOtherWorkspace(int w, const Vec3f& q) const;
  /// The headset's place in the scan frame.
  const Vec3f& sensor() const { return sensor_; }

 private:
  float screenM() const;  ///< The widest ICP radius: what a screen counts as explained.

  const Pack& pack_;
  const PackFile* file_;
  const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces_;
  const RegistrationOptions& options_;
  Vec3f sensor_;
  float baseM_;
  ScoreDistances distances_;
  IcpOptions wide_, narrow_, polish_;
  std::vector<Vec3f> scoreSource_, icpSource_, polishSource_, screenSource_, quickSource_;
  std::vector<Vec3f> wallSource_;           ///< Fine scan points on walls (firmness).
  RadiusGrid scanBaseGrid_;                 ///< The whole base scan, in its own frame.
  std::optional<ViewedDirections> viewed_;  ///< With options.coverageWhereLooked.
  std::optional<ScanDepthMap> depths_;      ///< With options.hiddenMarginM > 0.
  SightLineOptions sightLines_;
  WorkspaceBaseCache* cache_;
  std::vector<std::shared_ptr<const WorkspaceBase>> bases_;
};

}  // namespace plumb
