#include "headset/registration/WalkRegistration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "headset/registration/RegistrationFrames.h"
#include "headset/registration/RoomLocator.h"
#include "headset/registration/ScanPreparation.h"

namespace plumb {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f m", value);
  return text;
}

/// One pass along the walk, frame by frame, deciding when to register and with what prior.
class WalkRun {
  static constexpr std::size_t kMaxWindowFrames = 8;

 public:
  WalkRun(const RecordingReader& reader, const RegistrationModel& model,
          const RegistrationOptions& options, const WalkTrackingOptions& walk,
          const FusionOptions& fusion, const Progress& progress)
      : reader_(reader),
        model_(model),
        options_(options),
        walk_(walk),
        fusion_(fusion),
        progress_(progress),
        rooms_(model.pack()) {
    out_.odometry = walkOdometry(reader, walk.odometry);
  }

  WalkRegistration run() {
    const auto start = Clock::now();
    const std::size_t n = reader_.frameCount();
    out_.trend = walk_.trend;
    out_.livePoses.resize(n);
    out_.hasLivePose.assign(n, 0);
    for (std::size_t f = 0; f < n; ++f) {
      progress_.update("registering the walk", double(f) / double(n));
      if (brokeAt(f)) {
        lost_ = true;
        stretch_.clear();
      }
      if (const std::optional<Trigger> t = trigger(f)) attempt(f, *t);
      if (!stretch_.empty()) {
        out_.livePoses[f] = trendAt(f, f);
        out_.hasLivePose[f] = 1;
      }
    }
    closeSegment(n - 1);
    listRooms();
    out_.seconds = secondsSince(start);
    return std::move(out_);
  }

 private:
  struct Trigger {
    std::string why;
    bool kidnapped = false;
  };

  const WalkOdometry& odo() const { return out_.odometry; }
  double timeOf(std::size_t f) const { return double(odo().timestamps[f]) * 1e-7; }
  bool brokeAt(std::size_t f) const {
    return std::any_of(odo().breaks.begin(), odo().breaks.end(),
                       [&](const TrackingBreak& b) { return b.frame == f; });
  }
  /// The first frame of the window ending at `f`: at most `seconds` long and `metres` walked
  /// (across more, tracking's drift would smear the scan), within its tracking stretch.
  std::size_t windowStart(std::size_t f, double seconds, double metres) const {
    std::size_t first = f;
    const std::size_t stretch = odo().sinceBreak(f);
    while (first > stretch && timeOf(f) - timeOf(first - 1) <= seconds &&
           odo().walkedM[f] - odo().walkedM[first - 1] <= metres)
      --first;
    return first;
  }
  /// The trend of the stretch's registrations so far at frame `f`, turning about the head at
  /// frame `pivot`.
  Eigen::Matrix4d trendAt(std::size_t f, std::size_t pivot) const {
    return driftTrendAt(stretch_, odo().walkedM[f], odo().heads[pivot], true, walk_.trend);
  }
  int roomAt(std::size_t f, const Eigen::Matrix4d& pose) const {
    const Vec3d head = (pose * odo().heads[f].homogeneous()).head<3>() - model_.pack().origin;
    return rooms_.at(head.cast<float>());
  }

  std::optional<Trigger> trigger(std::size_t f) const {
    const double sinceStretch = timeOf(f) - timeOf(odo().sinceBreak(f));
    if (!pose_) {  // never registered: the start's turn, then windows of that length
      const bool ready =
          odo().walkedM[f] - odo().walkedM[odo().sinceBreak(f)] >= walk_.startWalkM ||
          sinceStretch >= walk_.startWindowS || f + 1 == reader_.frameCount();
      const bool spaced =
          !lastAttempt_ || timeOf(f) - timeOf(*lastAttempt_) >= 0.5 * walk_.startWindowS;
      if (ready && spaced && sinceStretch >= walk_.minWindowS)
        return Trigger{attempts() ? "again, further along" : "the walk's start", true};
      return std::nullopt;
    }
    if (!walk_.reregister) return std::nullopt;
    if (held_) {  // a view waits for a second: as soon as a window apart from it is there
      const WalkAttempt& h = out_.attempts[*held_];
      const bool apart = timeOf(f) - timeOf(h.frame) >= 0.5 * walk_.windowS ||
                         odo().walkedM[f] - h.walkedM >= 0.5 * walk_.windowM;
      if (apart && f > *lastAttempt_ && sinceStretch >= walk_.minWindowS &&
          timeOf(f) - timeOf(*lastAttempt_) >= 0.5 * walk_.windowS)
        return Trigger{"a second view, to confirm the one at frame " + std::to_string(h.frame),
                       false};
    }
    if (lost_) {  // tracking broke since the pose: register again once the window has enough
      if (sinceStretch < walk_.minWindowS) return std::nullopt;
      if (lastAttempt_ && *lastAttempt_ >= odo().sinceBreak(f) &&
          odo().walkedM[f] - odo().walkedM[*lastAttempt_] < walk_.everyM)
        return std::nullopt;
      return Trigger{"after a tracking break (" + lastBreakWhy(f) + ")",
                     refusals_ >= walk_.refusalsBeforeKidnapped};
    }
    // Within a stretch the search stays near the trend, its radius growing with the walk
    // since the last pose: a refusal here is a poor view, not a lost pose, so it is never
    // kidnapped.
    const double walked = odo().walkedM[f] - odo().walkedM[*lastAttempt_];
    if (walked >= walk_.everyM) return Trigger{"walked " + metres(walked), false};
    const int room = roomAt(f, stretch_.empty() ? *pose_ : trendAt(f, f));
    if (room >= 0 && room != room_ && walked >= 1.0 && sinceStretch >= walk_.minWindowS)
      return Trigger{"entered " + model_.pack().workspaces[std::size_t(room)].name, false};
    return std::nullopt;
  }
  std::string lastBreakWhy(std::size_t f) const {
    std::string why;
    for (const TrackingBreak& b : odo().breaks)
      if (b.frame <= f) why = b.why;
    return why;
  }
  std::size_t attempts() const { return out_.attempts.size(); }

  /// The frames `first` to `last` fused, at most kMaxWindowFrames of them.
  FusedScan fuse(std::size_t first, std::size_t last) const {
    ScanFusion fusion(fusion_);
    // At most kMaxWindowFrames, evenly spread: neighbouring frames see nearly the same.
    const std::size_t stride =
        std::max<std::size_t>(1, (last - first + kMaxWindowFrames) / kMaxWindowFrames);
    for (std::size_t f = first; f <= last; ++f) {
      if ((last - f) % stride != 0) continue;  // the last frame always
      fusion.addFrame(reader_.frame(f), reader_.lut(), reader_.rig2cam());
    }
    return fusion.result();
  }

  PosePrior priorAt(std::size_t f) const {
    PosePrior prior;
    prior.T_bim_from_world = stretch_.empty() ? *pose_ : trendAt(f, f);
    const double since = odo().walkedM[f] - odo().walkedM[poseFrame_];
    prior.radiusM = float(walk_.baseRadiusM + walk_.driftShare * since);
    prior.headingDeg = float(walk_.baseHeadingDeg + walk_.headingDegPerM * since);
    if (lost_) {
      prior.radiusM += walk_.breakRadiusM;
      prior.headingDeg += walk_.breakHeadingDeg;
    }
    return prior;
  }

  void attempt(std::size_t f, const Trigger& t) {
    const auto start = Clock::now();
    WalkAttempt a;
    a.frame = f;
    a.timestamp = odo().timestamps[f];
    a.why = t.why;
    a.kidnapped = t.kidnapped || !pose_;
    // A kidnapped search takes the longer window (at the start, the wearer's turn standing);
    // both end where the wearer walked windowM.
    a.firstFrame = a.kidnapped ? windowStart(f, walk_.startWindowS, walk_.windowM)
                               : windowStart(f, walk_.windowS, walk_.windowM);
    a.walkedM = odo().walkedM[f];
    a.anchorWalkedM = 0.5 * (odo().walkedM[a.firstFrame] + a.walkedM);
    RegistrationOptions o = options_;
    o.prior.pose.reset();
    if (!a.kidnapped) {
      o.prior.pose = priorAt(f);
      o.prior.workspaces.clear();  // the room the wearer named is where the walk started
    }
    const FusedScan fused = fuse(a.firstFrame, f);
    a.fuseSeconds = secondsSince(start);
    const PreparedScan scan = prepareScan(fused, model_.pack().parameters, o);
    a.prepareSeconds = secondsSince(start) - a.fuseSeconds;
    const RegistrationResult r = model_.registerScan(scan, o);
    a.status = r.status;
    a.reason = r.reason;
    a.workspace = r.workspace;
    a.workspaceName = r.workspaceName;
    a.T_bim_from_world = r.T_bim_from_world;
    a.fitness = r.fitness;
    a.inlierRmse = r.inlierRmse;
    a.score = r.score;
    a.coverage = r.coverage;
    a.firmness = r.firmness;
    a.movedM = r.priorMovedM;
    a.turnedDeg = r.priorTurnedDeg;
    a.accepted = r.status == RegistrationStatus::Registered && taken(f, a);
    a.seconds = secondsSince(start);
    lastAttempt_ = f;
    if (a.accepted)
      accept(f, a);
    else if (held_ && *held_ == out_.attempts.size())
      hold(f, a);
    else
      ++refusals_;
    out_.attempts.push_back(std::move(a));
  }

  /// How far `pose` puts the head of frame `f` from where `expected` does, and how far it
  /// turns it.
  std::pair<double, double> offFrom(const Eigen::Matrix4d& pose, const Eigen::Matrix4d& expected,
                                    std::size_t f) const {
    const PoseError e = poseError(pose, expected, odo().heads[f]);
    return {e.translationM, e.rotationDeg};
  }

  /// Whether the geometry's pose `a` is taken: when it agrees with the trend of the stretch;
  /// otherwise (no trend yet: the walk's first view, the first after a break; or off the trend)
  /// it is held, and taken with the next view when that one, on a window apart from it,
  /// agrees with it: two views that agree outweigh the trend, and no view alone starts one.
  bool taken(std::size_t f, WalkAttempt& a) {
    if (!walk_.reregister) return true;  // the baseline: its one registration as it comes
    if (!stretch_.empty()) {
      const auto [offM, offDeg] = offFrom(a.T_bim_from_world, trendAt(f, f), f);
      if (offM <= gateAt(f) && offDeg <= walk_.gateDeg) {
        held_.reset();
        return true;
      }
      char text[200];
      std::snprintf(text, sizeof text,
                    "the room's geometry puts the headset %.0f cm and %.1f degrees from where "
                    "the walk's tracking has it; the walk keeps its pose until a second view "
                    "agrees",
                    100 * offM, offDeg);
      a.reason = text;
    } else {
      a.reason = a.kidnapped ? "a first view; the walk waits for a second to agree"
                             : "a first view after tracking broke; the walk waits for a second "
                               "to agree";
    }
    // Windows that share more than half their frames share their errors: not a second view.
    const auto apart = [&](const WalkAttempt& h) {
      return a.firstFrame > (h.firstFrame + h.frame) / 2;
    };
    // A view held further back than two windows is no check on this one: tracking drifted
    // too much between them.
    if (held_ && a.walkedM - out_.attempts[*held_].walkedM > 2 * walk_.windowM) held_.reset();
    if (held_ && apart(out_.attempts[*held_])) {
      const WalkAttempt& h = out_.attempts[*held_];
      const double drift = walk_.driftShare * (a.walkedM - h.walkedM);
      const auto [offM, offDeg] = offFrom(a.T_bim_from_world, h.T_bim_from_world, f);
      if (offM <= walk_.gateM + drift && offDeg <= walk_.gateDeg) {
        stretch_.clear();
        out_.attempts[*held_].accepted = true;
        stretch_.push_back({h.anchorWalkedM, h.T_bim_from_world});
        held_.reset();
        a.reason.clear();
        return true;
      }
    }
    held_ = out_.attempts.size();
    return false;
  }
  /// The trend's gate at frame `f`: gateM and gateShare of the walk since its last sample.
  double gateAt(std::size_t f) const {
    return walk_.gateM + walk_.gateShare * (odo().walkedM[f] - stretch_.back().walkedM);
  }

  /// A view held for a second to agree: the prior of the next (the walk has no live pose from
  /// it yet).
  void hold(std::size_t f, const WalkAttempt& a) {
    pose_ = a.T_bim_from_world;
    poseFrame_ = f;
  }

  void accept(std::size_t f, const WalkAttempt& a) {
    closeSegment(f - 1);
    pose_ = a.T_bim_from_world;
    poseFrame_ = f;
    room_ = a.workspace;
    refusals_ = 0;
    lost_ = false;
    stretch_.push_back({a.anchorWalkedM, a.T_bim_from_world});
    open_ = WalkSegment{f, f, attempts(), a.T_bim_from_world, 0.0};
  }
  /// Ends the open segment at `last` (or at the frame before a break after it).
  void closeSegment(std::size_t last) {
    if (!open_) return;
    for (const TrackingBreak& b : odo().breaks)
      if (b.frame > open_->firstFrame && b.frame <= last) last = b.frame - 1;
    open_->lastFrame = last;
    open_->driftBoundM =
        walk_.driftShare * (odo().walkedM[last] - odo().walkedM[open_->firstFrame]);
    out_.segments.push_back(*open_);
    open_.reset();
  }

  void listRooms() {
    for (std::size_t f = 0; f < reader_.frameCount(); ++f) {
      const std::optional<Eigen::Matrix4d> review = out_.review(f);
      if (!review) continue;
      const int room = roomAt(f, *review);
      const bool known = std::any_of(out_.rooms.begin(), out_.rooms.end(),
                                     [&](const WalkRoomVisit& v) { return v.workspace == room; });
      if (room < 0 || known) continue;
      out_.rooms.push_back(
          {room, model_.pack().workspaces[std::size_t(room)].name, f, odo().timestamps[f]});
    }
  }

  const RecordingReader& reader_;
  const RegistrationModel& model_;
  const RegistrationOptions& options_;
  const WalkTrackingOptions& walk_;
  const FusionOptions& fusion_;
  const Progress& progress_;
  RoomLocator rooms_;
  WalkRegistration out_;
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

}  // namespace

std::optional<Eigen::Matrix4d> WalkRegistration::live(std::size_t frame) const {
  if (frame >= hasLivePose.size() || !hasLivePose[frame]) return std::nullopt;
  return livePoses[frame];
}

std::optional<Eigen::Matrix4d> WalkRegistration::review(std::size_t frame) const {
  if (frame >= odometry.walkedM.size()) return std::nullopt;
  const std::size_t stretch = odometry.sinceBreak(frame);
  std::size_t end = odometry.walkedM.size();
  for (const TrackingBreak& b : odometry.breaks)
    if (b.frame > frame) end = std::min(end, b.frame);
  std::vector<DriftSample> samples;
  for (const WalkAttempt& a : attempts)
    if (a.accepted && a.frame >= stretch && a.frame < end)
      samples.push_back({a.anchorWalkedM, a.T_bim_from_world});
  if (samples.empty()) return std::nullopt;
  return driftTrendAt(samples, odometry.walkedM[frame], odometry.heads[frame], false, trend);
}

std::size_t WalkRegistration::accepted() const {
  return std::size_t(std::count_if(attempts.begin(), attempts.end(),
                                   [](const WalkAttempt& a) { return a.accepted; }));
}

WalkRegistration registerWalk(const RecordingReader& reader, const RegistrationModel& model,
                              const RegistrationOptions& options, const WalkTrackingOptions& walk,
                              const FusionOptions& fusion, const Progress& progress) {
  if (reader.frameCount() == 0) return {};
  return WalkRun(reader, model, options, walk, fusion, progress).run();
}

}  // namespace plumb
