#pragma once
// A walk registered as it is walked, frame by frame (WalkRegistration.h tells the method): the
// headset feeds each depth frame as it arrives and shows the live pose the tracker gives back;
// a recording is fed the same way. Part of the headset engine.
//
// Frames come with their images, kept while a registration window may still reach them (the
// longest window, startWindowS), or, for a recording that can be read again, as timestamps and
// poses with a way to read a frame's images when a window fuses it.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "headset/capture/Recording.h"
#include "headset/registration/RoomLocator.h"
#include "headset/registration/WalkRegistration.h"

namespace plumb {

/// Reads frame `f` (its index in the order fed) again, images and all.
using FrameReader = std::function<DepthFrame(std::size_t f)>;

class WalkTracker {
 public:
  /// `lut` and `rig2cam` as in Recording. `frameIntervalS`: the recording's usual frame
  /// interval when known (WalkOdometry); otherwise learnt from the frames as they come.
  /// `reread`: how to read a fed frame again; without it the tracker keeps the recent frames'
  /// depth images itself. The model must outlive the tracker.
  WalkTracker(const RegistrationModel& model, RegistrationOptions options,
              const WalkTrackingOptions& walk, const FusionOptions& fusion,
              std::vector<Eigen::Vector3f> lut, const Eigen::Matrix4d& rig2cam,
              std::optional<double> frameIntervalS = std::nullopt, FrameReader reread = {});
  ~WalkTracker();
  WalkTracker(const WalkTracker&) = delete;
  WalkTracker& operator=(const WalkTracker&) = delete;

  /// The next frame, with its images (kept while a window may reach them, depth only).
  /// Returns true when the tracker registered at it (the last of attempts()). Throws
  /// Error(InvalidArgument) for a frame not after the one before or not 320 x 288.
  bool addFrame(DepthFrame frame);
  /// The next frame's timestamp and pose alone, its images read through `reread` when fused.
  bool addPose(std::uint64_t timestamp, const Eigen::Matrix4d& rig2world);

  std::size_t frameCount() const;
  /// The pose the headset shows now (at the last frame fed): none before the first accepted
  /// registration, or after a break until the next.
  std::optional<Eigen::Matrix4d> livePose() const;
  const std::vector<WalkAttempt>& attempts() const { return out_.attempts; }
  /// Frames whose depth images the tracker keeps (none with `reread`).
  std::size_t keptFrames() const { return kept_.size(); }

  /// Ends the walk: a last attempt when it never registered, the open segment closed, the
  /// rooms visited listed. The tracker takes no frame after.
  WalkRegistration finish();

 private:
  struct Trigger;
  struct KeptFrame {
    std::size_t index = 0;
    DepthFrame frame;
  };

  bool step();
  double timeOf(std::size_t f) const;
  bool brokeAt(std::size_t f) const;
  std::size_t windowStart(std::size_t f, double seconds, double metres) const;
  Eigen::Matrix4d trendAt(std::size_t f, std::size_t pivot) const;
  int roomAt(std::size_t f, const Eigen::Matrix4d& pose) const;
  std::optional<Trigger> trigger(std::size_t f, bool ending) const;
  std::optional<Trigger> startTrigger(std::size_t f, bool ending) const;
  std::string lastBreakWhy(std::size_t f) const;
  DepthFrame frameAt(std::size_t f) const;
  FusedScan fuse(std::size_t first, std::size_t last) const;
  PosePrior priorAt(std::size_t f) const;
  void attempt(std::size_t f, const Trigger& t);
  void takeResult(const RegistrationResult& r, WalkAttempt& a) const;
  std::pair<double, double> offFrom(const Eigen::Matrix4d& pose, const Eigen::Matrix4d& expected,
                                    std::size_t f) const;
  bool taken(std::size_t f, WalkAttempt& a);
  double gateAt(std::size_t f) const;
  void hold(std::size_t f, const WalkAttempt& a);
  void accept(std::size_t f, const WalkAttempt& a);
  void closeSegment(std::size_t last);
  void listRooms();
  void forgetOldFrames();

  const RegistrationModel& model_;
  RegistrationOptions options_;
  WalkTrackingOptions walk_;
  FusionOptions fusion_;
  std::vector<Eigen::Vector3f> lut_;
  Eigen::Matrix4d rig2cam_ = Eigen::Matrix4d::Identity();
  FrameReader reread_;
  RoomLocator rooms_;
  OdometryBuilder odometry_;
  std::deque<KeptFrame> kept_;  ///< Without reread_: the frames a window may still reach.
  WalkRegistration out_;
  double elapsedSeconds_ = 0;
  bool finished_ = false;
  std::optional<Eigen::Matrix4d> pose_;  ///< The last accepted registration's.
  std::vector<DriftSample> stretch_;     ///< Accepted since the last break.
  std::size_t poseFrame_ = 0;
  int room_ = -1;
  bool lost_ = false;  ///< Tracking broke since pose_.
  int refusals_ = 0;   ///< In a row.
  /// The attempt held for a second view to agree (taken() refused it for now).
  std::optional<std::size_t> held_;
  std::optional<std::size_t> lastAttempt_;
  std::optional<WalkSegment> open_;
};

}  // namespace plumb
