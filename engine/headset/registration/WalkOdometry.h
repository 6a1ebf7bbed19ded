#pragma once
// What the headset's own tracking says of a walk, read from the recording's poses alone (no
// images): where the head was, how far it walked, and where tracking broke. A break is a gap in
// the frames (the device gives no pose while tracking is lost) or a step no head makes between
// two frames (too fast, or turned too fast): after it, the world the poses are in is not the
// one before, so a registration from before no longer holds and no capture may span it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "headset/capture/RecordingReader.h"

namespace plumb {

struct OdometryOptions {
  /// A gap longer than this many times the recording's usual frame interval, and at least
  /// minGapS, is a loss of tracking.
  double gapFactor = 2.5;
  double minGapS = 0.5;
  double maxSpeedMps = 3.0;       ///< A walker's head does not move faster between frames.
  double maxTurnDegPerS = 300.0;  ///< Nor turn faster.
};

struct TrackingBreak {
  std::size_t frame = 0;  ///< The first frame after the break.
  std::uint64_t timestamp = 0;
  /// Why: "tracking lost for 2.1 s", "the head moved 4.2 m in 0.2 s", ...
  std::string why;
};

struct WalkOdometry {
  std::vector<std::uint64_t> timestamps;
  std::vector<Eigen::Vector3d> heads;  ///< Head position per frame, in the world frame.
  std::vector<double> walkedM;         ///< Along the head's path, breaks not counted.
  std::vector<TrackingBreak> breaks;
  double frameIntervalS = 0.2;  ///< The usual interval (the median).

  /// The last break at or before `frame` (its first frame), or 0 when none.
  std::size_t sinceBreak(std::size_t frame) const;
};

/// Builds a walk's odometry frame by frame, as the frames arrive (a headset walking).
class OdometryBuilder {
 public:
  /// `intervalS`: the usual frame interval when it is known (a whole recording's median);
  /// otherwise the median of the last intervals seen, so that a device's frame rate is
  /// learnt as it goes.
  explicit OdometryBuilder(const OdometryOptions& options = {},
                           std::optional<double> intervalS = std::nullopt);
  /// The next frame. Throws Error(InvalidArgument) when its timestamp is not after the last.
  void add(std::uint64_t timestamp, const Eigen::Matrix4d& rig2world);
  const WalkOdometry& odometry() const { return out_; }
  WalkOdometry take() { return std::move(out_); }

 private:
  static constexpr std::size_t kIntervalsKept = 31;
  double usualInterval() const;

  OdometryOptions options_;
  std::optional<double> intervalS_;
  std::vector<double> recentIntervals_;  ///< A ring of the last kIntervalsKept.
  std::size_t intervalsSeen_ = 0;
  Eigen::Matrix4d last_ = Eigen::Matrix4d::Identity();
  WalkOdometry out_;
};

/// The median interval between `timestamps` (FILETIME), seconds; 0.2 with fewer than two.
double medianFrameInterval(const std::vector<std::uint64_t>& timestamps);
/// The same over a recording's frames (their timestamps alone, no image read).
double medianFrameInterval(const RecordingReader& reader);

WalkOdometry walkOdometry(const RecordingReader& reader, const OdometryOptions& options = {});

}  // namespace plumb
