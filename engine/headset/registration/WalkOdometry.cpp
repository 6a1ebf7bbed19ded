#include "headset/registration/WalkOdometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "headset/common/Error.h"

namespace plumb {
namespace {

std::string oneDecimal(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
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

double medianFrameInterval(const std::vector<std::uint64_t>& timestamps) {
  std::vector<double> intervals;
  for (std::size_t k = 1; k < timestamps.size(); ++k)
    intervals.push_back(double(timestamps[k] - timestamps[k - 1]) * 1e-7);
  if (intervals.empty()) return 0.2;
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  return intervals[intervals.size() / 2];
}

OdometryBuilder::OdometryBuilder(const OdometryOptions& options, std::optional<double> intervalS)
    : options_(options), intervalS_(intervalS) {
  if (intervalS_) out_.frameIntervalS = *intervalS_;
}

double OdometryBuilder::usualInterval() const {
  if (intervalS_) return *intervalS_;
  std::vector<double> sorted = recentIntervals_;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return sorted[sorted.size() / 2];
}

void OdometryBuilder::add(std::uint64_t timestamp, const Eigen::Matrix4d& rig2world) {
  const std::size_t f = out_.timestamps.size();
  if (f > 0 && timestamp <= out_.timestamps.back())
    throw Error(ErrorCode::InvalidArgument, "",
                "frame " + std::to_string(f) + " is not after the frame before it (timestamp " +
                    std::to_string(timestamp) + " after " + std::to_string(out_.timestamps.back()) +
                    ")");
  out_.timestamps.push_back(timestamp);
  out_.heads.emplace_back(rig2world.topRightCorner<3, 1>());
  if (f == 0) {
    out_.walkedM.push_back(0.0);
    last_ = rig2world;
    return;
  }
  const double dt = double(timestamp - out_.timestamps[f - 1]) * 1e-7;
  // The frame rate learnt from the frames so far, this interval not yet among them; the first
  // interval is the frame rate itself (no gap can be told from it).
  if (!intervalS_) out_.frameIntervalS = recentIntervals_.empty() ? dt : usualInterval();
  const std::string why = breakBetween(last_, rig2world, dt, out_.frameIntervalS, options_);
  if (!intervalS_) {
    if (recentIntervals_.size() < kIntervalsKept)
      recentIntervals_.push_back(dt);
    else
      recentIntervals_[intervalsSeen_ % kIntervalsKept] = dt;
    ++intervalsSeen_;
  }
  last_ = rig2world;
  if (!why.empty()) {
    out_.breaks.push_back({f, timestamp, why});
    out_.walkedM.push_back(out_.walkedM.back());
    return;
  }
  out_.walkedM.push_back(out_.walkedM.back() + (out_.heads[f] - out_.heads[f - 1]).norm());
}

double medianFrameInterval(const RecordingReader& reader) {
  std::vector<std::uint64_t> timestamps;
  timestamps.reserve(reader.frameCount());
  for (std::size_t f = 0; f < reader.frameCount(); ++f) timestamps.push_back(reader.timestamp(f));
  return medianFrameInterval(timestamps);
}

WalkOdometry walkOdometry(const RecordingReader& reader, const OdometryOptions& options) {
  OdometryBuilder builder(options, medianFrameInterval(reader));
  for (std::size_t f = 0; f < reader.frameCount(); ++f)
    builder.add(reader.timestamp(f), reader.rig2world(f));
  return builder.take();
}

}  // namespace plumb
