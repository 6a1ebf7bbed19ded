#include "headset/registration/WalkOdometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

namespace plumb {
namespace {

std::string oneDecimal(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

double medianInterval(const std::vector<std::uint64_t>& timestamps) {
  std::vector<double> intervals;
  for (std::size_t k = 1; k < timestamps.size(); ++k)
    intervals.push_back(double(timestamps[k] - timestamps[k - 1]) * 1e-7);
  if (intervals.empty()) return 0.2;
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  return intervals[intervals.size() / 2];
}

/// Why tracking broke between two frames `dt` apart, or empty when it did not.
std::string breakBetween(const Eigen::Matrix4d& before, const Eigen::Matrix4d& after, double dt,
                         double intervalS, const OdometryOptions& o) {
  if (dt > std::max(o.minGapS, o.gapFactor * intervalS))
    return "tracking lost for " + oneDecimal(dt) + " s";
  const double moved = (after.topRightCorner<3, 1>() - before.topRightCorner<3, 1>()).norm();
  if (moved > o.maxSpeedMps * dt)
    return "the head moved " + oneDecimal(moved) + " m in " + oneDecimal(dt) + " s";
  const Eigen::Matrix3d turn =
      before.topLeftCorner<3, 3>().transpose() * after.topLeftCorner<3, 3>();
  const double turnedDeg = Eigen::AngleAxisd(turn).angle() * 180.0 / M_PI;
  if (turnedDeg > o.maxTurnDegPerS * dt)
    return "the head turned " + oneDecimal(turnedDeg) + " degrees in " + oneDecimal(dt) + " s";
  return {};
}

}  // namespace

std::size_t WalkOdometry::sinceBreak(std::size_t frame) const {
  std::size_t first = 0;
  for (const TrackingBreak& b : breaks)
    if (b.frame <= frame) first = b.frame;
  return first;
}

WalkOdometry walkOdometry(const RecordingReader& reader, const OdometryOptions& options) {
  WalkOdometry out;
  const std::size_t n = reader.frameCount();
  for (std::size_t f = 0; f < n; ++f) out.timestamps.push_back(reader.timestamp(f));
  out.frameIntervalS = medianInterval(out.timestamps);
  for (std::size_t f = 0; f < n; ++f) {
    const Eigen::Matrix4d& pose = reader.rig2world(f);
    out.heads.emplace_back(pose.topRightCorner<3, 1>());
    if (f == 0) {
      out.walkedM.push_back(0.0);
      continue;
    }
    const double dt = double(out.timestamps[f] - out.timestamps[f - 1]) * 1e-7;
    const std::string why =
        breakBetween(reader.rig2world(f - 1), pose, dt, out.frameIntervalS, options);
    if (!why.empty()) {
      out.breaks.push_back({f, out.timestamps[f], why});
      out.walkedM.push_back(out.walkedM.back());
      continue;
    }
    out.walkedM.push_back(out.walkedM.back() + (out.heads[f] - out.heads[f - 1]).norm());
  }
  return out;
}

}  // namespace plumb
