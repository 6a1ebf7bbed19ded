#include "core/AlignmentFeedback.h"

#include "headset/common/Error.h"

namespace plumb {

AlignmentFeedback::AlignmentFeedback(const RegisterOutcome& outcome)
    : model_(outcome.keptBase), packOrigin_(outcome.packOrigin) {
  if (!model_)
    throw Error(ErrorCode::InvalidArgument, {},
                "no registered workspace was kept for alignment feedback");
  distances_ = scoreDistances(outcome.options, float(outcome.packParameters.baseM));
  scanFromWorld_ = outcome.registration.scan.scanFromWorld;
  scan_ = stridedSubset(outcome.registration.scan.base.points, outcome.options.scoreSourcePoints);
  grid_ = std::make_unique<RadiusGrid>(model_->points, distances_.fit);
}

AlignmentFeedback::~AlignmentFeedback() = default;

Fitness AlignmentFeedback::at(const Eigen::Matrix4d& T_bim_from_world) const {
  return fitnessOf(scan_, packFromScan(T_bim_from_world, packOrigin_, scanFromWorld_),
                   SurfaceCloud{model_->points, model_->normals, *grid_}, distances_.fit,
                   distances_.onSurface);
}

}  // namespace plumb
