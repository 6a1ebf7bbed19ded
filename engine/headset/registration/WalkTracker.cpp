#include "headset/registration/WalkTracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "headset/common/Error.h"
#include "headset/registration/RegistrationFrames.h"
#include "headset/registration/ScanPreparation.h"

namespace plumb {
namespace {

using Clock = std::chrono::steady_clock;

/// At most this many frames of a window are fused, evenly spread: neighbouring frames see
/// nearly the same.
constexpr std::size_t kMaxWindowFrames = 8;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f m", value);
  return text;
}

}  // namespace

struct WalkTracker::Trigger {
  std::string why;
  bool kidnapped = false;
};

WalkTracker::WalkTracker(const RegistrationModel& model, RegistrationOptions options,
                         const WalkTrackingOptions& walk, const FusionOptions& fusion,
                         std::vector<Eigen::Vector3f> lut, const Eigen::Matrix4d& rig2cam,
                         std::optional<double> frameIntervalS, FrameReader reread)
    : model_(model),
      options_(std::move(options)),
      walk_(walk),
      fusion_(fusion),
      lut_(std::move(lut)),
      reread_(std::move(reread)),
      rooms_(model.pack()),
      odometry_(walk_.odometry, frameIntervalS) {
  rig2cam_ = rig2cam;  // Eigen's fixed-size matrices go by reference
  const std::size_t pixels = std::size_t(kLongThrowWidth) * kLongThrowHeight;
  if (lut_.size() != pixels)
    throw Error(ErrorCode::InvalidArgument, "",
                "the ray table has " + std::to_string(lut_.size()) + " rays, not " +
                    std::to_string(pixels) + " (320 x 288)");
  out_.trend = walk_.trend;
}

WalkTracker::~WalkTracker() = default;

bool WalkTracker::addFrame(DepthFrame frame) {
  const std::size_t pixels = std::size_t(kLongThrowWidth) * kLongThrowHeight;
  if (frame.depthMm.size() != pixels)
    throw Error(ErrorCode::InvalidArgument, "",
                "frame " + std::to_string(frameCount()) + " has " +
                    std::to_string(frame.depthMm.size()) + " depth pixels, not " +
                    std::to_string(pixels) + " (320 x 288)");
  if (finished_) throw Error(ErrorCode::InvalidArgument, "", "the walk has finished");
  odometry_.add(frame.timestamp, frame.rig2world);
  if (!reread_) {
    frame.activeBrightness.clear();
    frame.activeBrightness.shrink_to_fit();
    kept_.push_back({frameCount() - 1, std::move(frame)});
    forgetOldFrames();
  }
  return step();
}

bool WalkTracker::addPose(std::uint64_t timestamp, const Eigen::Matrix4d& rig2world) {
  if (!reread_)
    throw Error(ErrorCode::InvalidArgument, "",
                "a walk tracker without a way to read frames again needs each frame's images");
  if (finished_) throw Error(ErrorCode::InvalidArgument, "", "the walk has finished");
  odometry_.add(timestamp, rig2world);
  return step();
}

std::size_t WalkTracker::frameCount() const {
  return odometry_.odometry().timestamps.size();
}

void WalkTracker::forgetOldFrames() {
  // A window reaches back at most the longer of its two lengths from the frame it ends at.
  const double reach = std::max(walk_.startWindowS, walk_.windowS);
  const std::size_t last = frameCount() - 1;
  while (timeOf(last) - timeOf(kept_.front().index) > reach) kept_.pop_front();
}

bool WalkTracker::step() {
  const auto start = Clock::now();
  const std::size_t f = frameCount() - 1;
  if (brokeAt(f)) {
    lost_ = true;
    stretch_.clear();
  }
  const std::size_t attemptsBefore = out_.attempts.size();
  if (const std::optional<Trigger> t = trigger(f, false)) attempt(f, *t);
  out_.livePoses.emplace_back(stretch_.empty() ? Eigen::Matrix4d::Identity() : trendAt(f, f));
  out_.hasLivePose.push_back(stretch_.empty() ? 0 : 1);
  elapsedSeconds_ += secondsSince(start);
  return out_.attempts.size() > attemptsBefore;
}

std::optional<Eigen::Matrix4d> WalkTracker::livePose() const {
  if (out_.hasLivePose.empty() || !out_.hasLivePose.back()) return std::nullopt;
  return out_.livePoses.back();
}

WalkRegistration WalkTracker::finish() {
  if (finished_) throw Error(ErrorCode::InvalidArgument, "", "the walk has finished");
  finished_ = true;
  const std::size_t n = frameCount();
  if (n == 0) return {};
  const auto start = Clock::now();
  // A walk that never registered tries once more on its last frame, with what it has.
  const std::size_t f = n - 1;
  if (lastAttempt_ != f) {
    if (const std::optional<Trigger> t = trigger(f, true); t && !pose_) {
      attempt(f, *t);
      if (!stretch_.empty()) {
        out_.livePoses[f] = trendAt(f, f);
        out_.hasLivePose[f] = 1;
      }
    }
  }
  closeSegment(n - 1);
  out_.odometry = odometry_.take();
  listRooms();
  kept_.clear();
  out_.seconds = elapsedSeconds_ + secondsSince(start);
  return std::move(out_);
}

double WalkTracker::timeOf(std::size_t f) const {
  return double(odometry_.odometry().timestamps[f]) * 1e-7;
}

bool WalkTracker::brokeAt(std::size_t f) const {
  const auto& breaks = odometry_.odometry().breaks;
  return std::any_of(breaks.begin(), breaks.end(),
                     [&](const TrackingBreak& b) { return b.frame == f; });
}

std::size_t WalkTracker::windowStart(std::size_t f, double seconds, double metres) const {
  // At most `seconds` long and `metres` walked (across more, tracking's drift would smear the
  // scan), within its tracking stretch.
  const WalkOdometry& odo = odometry_.odometry();
  std::size_t first = f;
  const std::size_t stretch = odo.sinceBreak(f);
  while (first > stretch && timeOf(f) - timeOf(first - 1) <= seconds &&
         odo.walkedM[f] - odo.walkedM[first - 1] <= metres)
    --first;
  return first;
}

Eigen::Matrix4d WalkTracker::trendAt(std::size_t f, std::size_t pivot) const {
  const WalkOdometry& odo = odometry_.odometry();
  return driftTrendAt(stretch_, odo.walkedM[f], odo.heads[pivot], true, walk_.trend);
}

int WalkTracker::roomAt(std::size_t f, const Eigen::Matrix4d& pose) const {
  const Vec3d head =
      (pose * odometry_.odometry().heads[f].homogeneous()).head<3>() - model_.pack().origin;
  return rooms_.at(head.cast<float>());
}

std::optional<WalkTracker::Trigger> WalkTracker::startTrigger(std::size_t f, bool ending) const {
  // Never registered: the start's turn, then windows of that length.
  const WalkOdometry& odo = odometry_.odometry();
  const double sinceStretch = timeOf(f) - timeOf(odo.sinceBreak(f));
  const bool ready = odo.walkedM[f] - odo.walkedM[odo.sinceBreak(f)] >= walk_.startWalkM ||
                     sinceStretch >= walk_.startWindowS || ending;
  const bool spaced =
      !lastAttempt_ || timeOf(f) - timeOf(*lastAttempt_) >= 0.5 * walk_.startWindowS;
  if (ready && spaced && sinceStretch >= walk_.minWindowS)
    return Trigger{out_.attempts.empty() ? "the walk's start" : "again, further along", true};
  return std::nullopt;
}

std::optional<WalkTracker::Trigger> WalkTracker::trigger(std::size_t f, bool ending) const {
  if (!pose_) return startTrigger(f, ending);
  if (!walk_.reregister) return std::nullopt;
  const WalkOdometry& odo = odometry_.odometry();
  const double sinceStretch = timeOf(f) - timeOf(odo.sinceBreak(f));
  if (held_) {  // a view waits for a second: as soon as a window apart from it is there
    const WalkAttempt& h = out_.attempts[*held_];
    const bool apart = timeOf(f) - timeOf(h.frame) >= 0.5 * walk_.windowS ||
                       odo.walkedM[f] - h.walkedM >= 0.5 * walk_.windowM;
    if (apart && f > *lastAttempt_ && sinceStretch >= walk_.minWindowS &&
        timeOf(f) - timeOf(*lastAttempt_) >= 0.5 * walk_.windowS)
      return Trigger{"a second view, to confirm the one at frame " + std::to_string(h.frame),
                     false};
  }
  if (lost_) {  // tracking broke since the pose: register again once the window has enough
    if (sinceStretch < walk_.minWindowS) return std::nullopt;
    if (lastAttempt_ && *lastAttempt_ >= odo.sinceBreak(f) &&
        odo.walkedM[f] - odo.walkedM[*lastAttempt_] < walk_.everyM)
      return std::nullopt;
    return Trigger{"after a tracking break (" + lastBreakWhy(f) + ")",
                   refusals_ >= walk_.refusalsBeforeKidnapped};
  }
  // Within a stretch the search stays near the trend, its radius growing with the walk since
  // the last pose: a refusal here is a poor view, not a lost pose, so it is never kidnapped.
  const double walked = odo.walkedM[f] - odo.walkedM[*lastAttempt_];
  if (walked >= walk_.everyM) return Trigger{"walked " + metres(walked), false};
  const int room = roomAt(f, stretch_.empty() ? *pose_ : trendAt(f, f));
  if (room >= 0 && room != room_ && walked >= 1.0 && sinceStretch >= walk_.minWindowS)
    return Trigger{"entered " + model_.pack().workspaces[std::size_t(room)].name, false};
  return std::nullopt;
}

std::string WalkTracker::lastBreakWhy(std::size_t f) const {
  std::string why;
  for (const TrackingBreak& b : odometry_.odometry().breaks)
    if (b.frame <= f) why = b.why;
  return why;
}

DepthFrame WalkTracker::frameAt(std::size_t f) const {
  if (reread_) return reread_(f);
  for (const KeptFrame& k : kept_)
    if (k.index == f) return k.frame;
  throw Error(ErrorCode::InvalidArgument, "",
              "frame " + std::to_string(f) + " is no longer kept by the walk tracker");
}

FusedScan WalkTracker::fuse(std::size_t first, std::size_t last) const {
  ScanFusion fusion(fusion_);
  const std::size_t stride =
      std::max<std::size_t>(1, (last - first + kMaxWindowFrames) / kMaxWindowFrames);
  for (std::size_t f = first; f <= last; ++f) {
    if ((last - f) % stride != 0) continue;  // the last frame always
    fusion.addFrame(frameAt(f), lut_, rig2cam_);
  }
  return fusion.result();
}

PosePrior WalkTracker::priorAt(std::size_t f) const {
  const WalkOdometry& odo = odometry_.odometry();
  PosePrior prior;
  prior.T_bim_from_world = stretch_.empty() ? *pose_ : trendAt(f, f);
  const double since = odo.walkedM[f] - odo.walkedM[poseFrame_];
  prior.radiusM = float(walk_.baseRadiusM + walk_.driftShare * since);
  prior.headingDeg = float(walk_.baseHeadingDeg + walk_.headingDegPerM * since);
  if (lost_) {
    prior.radiusM += walk_.breakRadiusM;
    prior.headingDeg += walk_.breakHeadingDeg;
  }
  return prior;
}

void WalkTracker::takeResult(const RegistrationResult& r, WalkAttempt& a) const {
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
}

void WalkTracker::attempt(std::size_t f, const Trigger& t) {
  const auto start = Clock::now();
  const WalkOdometry& odo = odometry_.odometry();
  WalkAttempt a;
  a.frame = f;
  a.timestamp = odo.timestamps[f];
  a.why = t.why;
  a.kidnapped = t.kidnapped || !pose_;
  // A kidnapped search takes the longer window (at the start, the wearer's turn standing);
  // both end where the wearer walked windowM.
  a.firstFrame = a.kidnapped ? windowStart(f, walk_.startWindowS, walk_.windowM)
                             : windowStart(f, walk_.windowS, walk_.windowM);
  a.walkedM = odo.walkedM[f];
  a.anchorWalkedM = 0.5 * (odo.walkedM[a.firstFrame] + a.walkedM);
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
  takeResult(model_.registerScan(scan, o), a);
  a.accepted = a.status == RegistrationStatus::Registered && taken(f, a);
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

std::pair<double, double> WalkTracker::offFrom(const Eigen::Matrix4d& pose,
                                               const Eigen::Matrix4d& expected,
                                               std::size_t f) const {
  const PoseError e = poseError(pose, expected, odometry_.odometry().heads[f]);
  return {e.translationM, e.rotationDeg};
}

bool WalkTracker::taken(std::size_t f, WalkAttempt& a) {
  // Taken when it agrees with the trend of the stretch; otherwise (no trend yet: the walk's
  // first view, the first after a break; or off the trend) held, and taken with the next view
  // when that one, on a window apart from it, agrees with it: two views that agree outweigh
  // the trend, and no view alone starts one.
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
  // A view held further back than two windows is no check on this one: tracking drifted too
  // much between them.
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

double WalkTracker::gateAt(std::size_t f) const {
  return walk_.gateM +
         walk_.gateShare * (odometry_.odometry().walkedM[f] - stretch_.back().walkedM);
}

void WalkTracker::hold(std::size_t f, const WalkAttempt& a) {
  // A view held for a second to agree: the prior of the next (no live pose from it yet).
  pose_ = a.T_bim_from_world;
  poseFrame_ = f;
}

void WalkTracker::accept(std::size_t f, const WalkAttempt& a) {
  closeSegment(f - 1);
  pose_ = a.T_bim_from_world;
  poseFrame_ = f;
  room_ = a.workspace;
  refusals_ = 0;
  lost_ = false;
  stretch_.push_back({a.anchorWalkedM, a.T_bim_from_world});
  open_ = WalkSegment{f, f, out_.attempts.size(), a.T_bim_from_world, 0.0};
}

void WalkTracker::closeSegment(std::size_t last) {
  // Ends the open segment at `last`, or at the frame before a break after its start.
  if (!open_) return;
  const WalkOdometry& odo = odometry_.odometry();
  for (const TrackingBreak& b : odo.breaks)
    if (b.frame > open_->firstFrame && b.frame <= last) last = b.frame - 1;
  open_->lastFrame = last;
  open_->driftBoundM = walk_.driftShare * (odo.walkedM[last] - odo.walkedM[open_->firstFrame]);
  out_.segments.push_back(*open_);
  open_.reset();
}

void WalkTracker::listRooms() {
  // After finish() took the odometry into out_.
  for (std::size_t f = 0; f < out_.odometry.timestamps.size(); ++f) {
    const std::optional<Eigen::Matrix4d> review = out_.review(f);
    if (!review) continue;
    const Vec3d head =
        (*review * out_.odometry.heads[f].homogeneous()).head<3>() - model_.pack().origin;
    const int room = rooms_.at(head.cast<float>());
    const bool known = std::any_of(out_.rooms.begin(), out_.rooms.end(),
                                   [&](const WalkRoomVisit& v) { return v.workspace == room; });
    if (room < 0 || known) continue;
    out_.rooms.push_back(
        {room, model_.pack().workspaces[std::size_t(room)].name, f, out_.odometry.timestamps[f]});
  }
}

}  // namespace plumb
