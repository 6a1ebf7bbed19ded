#pragma once
// Live feedback while a pose is moved by hand (manual alignment): the fitness and inlier RMSE
// of the session's scan against the registered workspace at any T_bim_from_world, measured
// exactly as the registration measures them (the same scan subset, inlier distances and
// model cloud), in a few milliseconds, so the GUI can show them on every nudge.

#include <memory>
#include <vector>

#include "core/RegisterJob.h"
#include "headset/registration/Scoring.h"

namespace plumb {

class AlignmentFeedback {
 public:
  /// `outcome` must have kept a workspace (RegisterRequest::keepRegisteredWorkspace or
  /// keepWorkspace), whose scan fit it measures; Error(InvalidArgument) otherwise.
  explicit AlignmentFeedback(const RegisterOutcome& outcome);
  ~AlignmentFeedback();
  AlignmentFeedback(const AlignmentFeedback&) = delete;
  AlignmentFeedback& operator=(const AlignmentFeedback&) = delete;

  /// fitness (share of scan points within the inlier distance of the workspace), rmse and
  /// tight share, at `T_bim_from_world`.
  Fitness at(const Eigen::Matrix4d& T_bim_from_world) const;

 private:
  std::vector<Vec3f> scan_;  ///< Scan frame.
  Eigen::Matrix4d scanFromWorld_ = Eigen::Matrix4d::Identity();
  std::shared_ptr<const PackLevel> model_;
  std::unique_ptr<RadiusGrid> grid_;
  Vec3d packOrigin_;
  ScoreDistances distances_;
};

}  // namespace plumb
