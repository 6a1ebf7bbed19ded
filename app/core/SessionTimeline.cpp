#include "core/SessionTimeline.h"

#include "headset/common/Error.h"

namespace plumb {
namespace {

// The Long Throw image: 320 x 288, row-major.
constexpr std::size_t kWidth = 320, kHeight = 288;

}  // namespace

SessionTimeline::SessionTimeline(std::shared_ptr<const Recording> recording,
                                 const Eigen::Matrix4d& T_bim_from_world, const Vec3d& modelOrigin)
    : recording_(std::move(recording)) {
  Eigen::Matrix4d meshFromBim = Eigen::Matrix4d::Identity();
  meshFromBim.topRightCorner<3, 1>() = -modelOrigin;
  meshFromWorld_ = meshFromBim * T_bim_from_world;
  for (std::size_t f = 0; f < frames(); ++f)
    path_.push_back(
        (meshFromWorld_ * recording_->cameraToWorld(f).col(3)).head<3>().cast<float>().eval());
}

TimelineFrame SessionTimeline::frame(std::size_t index, std::size_t pixelStep,
                                     float frustumRangeM) const {
  if (index >= frames())
    throw Error(ErrorCode::InvalidArgument, {}, "no frame " + std::to_string(index));
  const Recording& r = *recording_;
  const Eigen::Matrix4d meshFromCamera = meshFromWorld_ * r.cameraToWorld(index);
  const auto place = [&](const Vec3f& cameraPoint) {
    return (meshFromCamera * cameraPoint.cast<double>().homogeneous())
        .head<3>()
        .cast<float>()
        .eval();
  };
  TimelineFrame out;
  out.eye = place(Vec3f::Zero());
  const DepthFrame& d = r.frames[index];
  for (std::size_t i = 0; i < d.depthMm.size() && i < r.lut.size();
       i += std::max<std::size_t>(1, pixelStep))
    if (d.depthMm[i] > 0) out.points.push_back(place(r.lut[i] * (float(d.depthMm[i]) / 1000.0f)));
  const std::array<std::size_t, 4> corners = {0, kWidth - 1, kWidth * kHeight - 1,
                                              kWidth * (kHeight - 1)};
  for (std::size_t k = 0; k < 4; ++k)
    out.farCorners[k] =
        corners[k] < r.lut.size() ? place(r.lut[corners[k]] * frustumRangeM) : out.eye;
  return out;
}

}  // namespace plumb
