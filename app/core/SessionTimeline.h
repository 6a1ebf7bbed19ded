#pragma once
// A reviewed session frame by frame, placed with its registration in the model's mesh frame:
// the headset's path, and for each depth frame the sensor's frustum and the points it saw.
// Plumb Studio's timeline draws it.

#include <array>
#include <memory>
#include <vector>

#include "headset/capture/Recording.h"
#include "headset/geometry/PointCloud.h"

namespace plumb {

struct TimelineFrame {
  Vec3f eye = Vec3f::Zero();
  std::array<Vec3f, 4> farCorners{};  ///< The image corners' rays at the frustum's range.
  std::vector<Vec3f> points;          ///< What the frame saw (every `pixelStep`-th pixel).
};

class SessionTimeline {
 public:
  /// Mesh frame = BIM frame - `modelOrigin`.
  SessionTimeline(std::shared_ptr<const Recording> recording,
                  const Eigen::Matrix4d& T_bim_from_world, const Vec3d& modelOrigin);

  std::size_t frames() const { return recording_ ? recording_->frames.size() : 0; }
  /// The sensor's position at every frame, mesh frame.
  const std::vector<Vec3f>& path() const { return path_; }
  /// Throws Error(InvalidArgument) for a frame out of range.
  TimelineFrame frame(std::size_t index, std::size_t pixelStep = 2,
                      float frustumRangeM = 3.5f) const;

 private:
  std::shared_ptr<const Recording> recording_;
  Eigen::Matrix4d meshFromWorld_ = Eigen::Matrix4d::Identity();
  std::vector<Vec3f> path_;
};

}  // namespace plumb
