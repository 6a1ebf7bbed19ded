#include "core/AlignmentFeedback.h"

#include "headset/common/Error.h"

namespace plumb {

AlignmentFeedback::AlignmentFeedback(const RegisterOutcome& outcome)
    : model_(outcome.registeredBase), packOrigin_(outcome.packOrigin) {
  if (!model_)
    throw Error(ErrorCode::InvalidArgument, {},
                "no registered workspace was kept for alignment feedback");
  const RegistrationOptions& o = outcome.options;
  const float baseM = float(outcome.packParameters.baseM);
  fitDistance_ = o.inlierFactor * baseM;
  tightDistance_ = o.icpRadiusFactors.empty() ? fitDistance_ : o.icpRadiusFactors.back() * baseM;
  scan_ = stridedSubset(outcome.registration.scan.base.points, o.scoreSourcePoints);
  grid_ = std::make_unique<RadiusGrid>(model_->points, fitDistance_);
}

AlignmentFeedback::~AlignmentFeedback() = default;

Fitness AlignmentFeedback::at(const Eigen::Matrix4d& T_bim_from_world) const {
  // Levelled scan -> world -> BIM -> pack (relative to the pack's origin).
  Eigen::Matrix4d packFromBim = Eigen::Matrix4d::Identity();
  packFromBim.topRightCorner<3, 1>() = -packOrigin_;
  const Eigen::Matrix4f pose =
      (packFromBim * T_bim_from_world * levelFromWorld().cast<double>().inverse()).cast<float>();
  return fitnessOf(scan_, pose, *grid_, fitDistance_, tightDistance_);
}

}  // namespace plumb
