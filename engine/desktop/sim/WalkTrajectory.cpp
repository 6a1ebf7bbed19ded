#include "desktop/sim/WalkTrajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include <Eigen/Geometry>

#include "desktop/sim/SensorSimulator.h"
#include "desktop/sim/SimulatedCapture.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTurnRate = kPi / 2;  ///< The fastest a walker's way turns, radians a second.

double wrapped(double angle) {
  return std::remainder(angle, 2 * kPi);
}

/// Where the walker stands and which way the body faces, at one frame's time.
struct BodySample {
  double timeS = 0;
  double walkedM = 0;
  Vec3f floor = Vec3f::Zero();
  double headingRad = 0;  ///< Mesh frame, from +X counter-clockwise.
  bool walking = false;
};

/// The body along the route, one sample per frame interval: the whole turn at the start, then
/// each leg walked at a steady pace with the way turning at most kTurnRate, and a half turn at
/// each stop.
class BodyPath {
 public:
  BodyPath(const WalkRoute& route, const WalkMotion& motion)
      : route_(route), motion_(motion), dt_(1.0 / motion.frameRateHz) {
    along_.push_back(0.0);
    for (std::size_t k = 1; k < route.corners.size(); ++k)
      along_.push_back(along_.back() + (route.corners[k] - route.corners[k - 1]).norm());
  }

  std::vector<BodySample> samples() {
    floor_ = route_.corners.front();
    heading_ = route_.corners.size() > 1 ? segmentHeading(0) : 0.0;
    turn(2 * kPi, motion_.startTurnS);
    for (std::size_t stop = 1; stop < route_.stops.size(); ++stop) {
      walkTo(route_.stops[stop]);
      turn(kPi, motion_.stopTurnS);
    }
    return std::move(out_);
  }

 private:
  double segmentHeading(std::size_t segment) const {
    const Vec3f step = route_.corners[segment + 1] - route_.corners[segment];
    return std::atan2(step.y(), step.x());
  }
  void emit(bool walking) {
    out_.push_back({time_, walked_, floor_, heading_, walking});
    time_ += dt_;
  }
  void turn(double angle, double seconds) {
    const int frames = std::max(1, int(std::lround(seconds / dt_)));
    for (int f = 0; f < frames; ++f) {
      emit(false);
      heading_ = wrapped(heading_ + angle / frames);
    }
  }
  /// Walks from where the body is to corner `corner`, a frame every `dt_`.
  void walkTo(std::size_t corner) {
    const double step = motion_.speedMps * dt_;
    while (walked_ + step < along_[corner]) {
      walked_ += step;
      while (segment_ + 1 < corner && along_[segment_ + 1] <= walked_) ++segment_;
      const double length = along_[segment_ + 1] - along_[segment_];
      const double t = length > 0 ? (walked_ - along_[segment_]) / length : 1.0;
      floor_ = route_.corners[segment_] +
               float(t) * (route_.corners[segment_ + 1] - route_.corners[segment_]);
      const double left = wrapped(segmentHeading(segment_) - heading_);
      heading_ = wrapped(heading_ + std::clamp(left, -kTurnRate * dt_, kTurnRate * dt_));
      emit(true);
    }
    walked_ = along_[corner];
    floor_ = route_.corners[corner];
    segment_ = std::min(corner, route_.corners.size() - 2);
  }

  const WalkRoute& route_;
  const WalkMotion& motion_;
  double dt_;
  std::vector<double> along_;  ///< Distance along the route to each corner.
  double time_ = 0, walked_ = 0, heading_ = 0;
  std::size_t segment_ = 0;
  Vec3f floor_ = Vec3f::Zero();
  std::vector<BodySample> out_;
};

/// rig -> mesh for a head at `eye` looking along `yaw` (from +X, counter-clockwise) and `pitch`
/// (up positive); the rig is x right, y up, z backward.
Eigen::Matrix4d meshFromRig(const Vec3d& eye, double yaw, double pitch) {
  const Vec3d forward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                      std::sin(pitch));
  const Vec3d up(-std::sin(pitch) * std::cos(yaw), -std::sin(pitch) * std::sin(yaw),
                 std::cos(pitch));
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = forward.cross(up);
  m.block<3, 1>(0, 1) = up;
  m.block<3, 1>(0, 2) = -forward;
  m.block<3, 1>(0, 3) = eye;
  return m;
}

/// A turn of `angle` about the world's vertical (+Y) through `centre`.
Eigen::Matrix4d turnAboutVertical(const Vec3d& centre, double angle) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, Vec3d::UnitY()).toRotationMatrix();
  m.topRightCorner<3, 1>() = centre - m.topLeftCorner<3, 3>() * centre;
  return m;
}

Eigen::Matrix4d slide(const Vec3d& by) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topRightCorner<3, 1>() = by;
  return m;
}

/// How the device's tracking drifts from the truth over the walk: `world` maps the true world
/// onto the reported one.
class Tracking {
 public:
  Tracking(const WalkDrift& drift, double percent, std::uint64_t seed)
      : drift_(drift), percent_(percent), rng_(seed) {
    nextJumpM_ = 10.0 + gapToNextJump();
  }

  /// Moves the drift on by the step to the head position `head` (true world) at `walkedM`;
  /// a jump is recorded in `jumps` when tracking is lost, and the drift jumps when found.
  /// Returns false while tracking is lost.
  bool step(const Vec3d& head, double timeS, double walkedM, std::vector<TrackingJump>& jumps) {
    const double metres = last_ ? (head - *last_).norm() : 0.0;
    last_ = head;
    std::normal_distribution<double> unit(0, 1);
    direction_ += 0.05 * std::sqrt(metres) * unit(rng_);
    const Vec3d along(std::cos(direction_), 0, std::sin(direction_));
    const double turn = drift_.headingDegPerSqrtM * kPi / 180 * std::sqrt(metres) * unit(rng_);
    const Vec3d reportedHead = (world * head.homogeneous()).head<3>();
    world = slide(percent_ / 100 * metres * along) * turnAboutVertical(reportedHead, turn) * world;
    if (lostUntilS_ && timeS >= *lostUntilS_) found(head, jumps);
    if (!lostUntilS_ && walkedM >= nextJumpM_) lose(timeS, walkedM, jumps);
    return !lostUntilS_;
  }

  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();

 private:
  double gapToNextJump() {
    if (drift_.jumpsPer100M <= 0) return std::numeric_limits<double>::infinity();
    return std::exponential_distribution<double>(drift_.jumpsPer100M / 100.0)(rng_);
  }
  void lose(double timeS, double walkedM, std::vector<TrackingJump>& jumps) {
    TrackingJump jump;
    jump.lostAtS = timeS;
    jump.walkedM = walkedM;
    jump.foundAtS = timeS + std::uniform_real_distribution<double>(1.0, 3.0)(rng_);
    lostUntilS_ = jump.foundAtS;
    jumps.push_back(jump);
  }
  void found(const Vec3d& head, std::vector<TrackingJump>& jumps) {
    std::uniform_real_distribution<double> unit(0, 1);
    TrackingJump& jump = jumps.back();
    jump.moveM = 0.2 + 0.8 * unit(rng_);
    jump.turnDeg = (unit(rng_) < 0.5 ? -1 : 1) * (1.0 + 9.0 * unit(rng_));
    const double way = 2 * kPi * unit(rng_);
    const Vec3d reportedHead = (world * head.homogeneous()).head<3>();
    world = slide(jump.moveM * Vec3d(std::cos(way), 0, std::sin(way))) *
            turnAboutVertical(reportedHead, jump.turnDeg * kPi / 180) * world;
    lostUntilS_.reset();
    nextJumpM_ = jump.walkedM + std::max(10.0, gapToNextJump());
  }

  const WalkDrift& drift_;
  double percent_;
  std::mt19937_64 rng_;
  double direction_ = 0;
  double nextJumpM_ = 0;
  std::optional<Vec3d> last_;
  std::optional<double> lostUntilS_;
};

}  // namespace

WalkTrajectory walkTrajectory(const WalkRoute& route, const WalkMotion& motion,
                              const WalkDrift& drift, std::uint64_t seed) {
  if (route.corners.empty())
    throw Error(ErrorCode::InvalidArgument, {}, "the walk's route is empty");
  if (!(motion.frameRateHz >= 1.0 && motion.frameRateHz <= 5.0))
    throw Error(ErrorCode::InvalidArgument, {}, "a walk is recorded at 1 to 5 frames a second");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  WalkTrajectory out;
  out.driftPercent = drift.driftPercent >= 0 ? drift.driftPercent : 0.3 + unit(rng);
  const std::vector<BodySample> body = BodyPath(route, motion).samples();
  const auto eyeOf = [&](const BodySample& b) {
    return (b.floor.cast<double>() + Vec3d(0, 0, motion.eyeHeightM)).eval();
  };
  out.T_mesh_from_world =
      bimFromCaptureStart(body.front().headingRad * 180 / kPi, eyeOf(body.front())) *
      randomAppStart(motion.appStartM, rng()).inverse();
  const Eigen::Matrix4d worldFromMesh = out.T_mesh_from_world.inverse();
  Tracking tracking(drift, out.driftPercent, rng());
  const double glancePhase = 2 * kPi * unit(rng), nodPhase = 2 * kPi * unit(rng);
  const double pitchMid = 0.5 * (motion.pitchUpDeg - motion.pitchDownDeg) * kPi / 180;
  const double pitchSwing = 0.5 * (motion.pitchUpDeg + motion.pitchDownDeg) * kPi / 180;
  for (const BodySample& b : body) {
    const double glance = b.walking
                              ? motion.glanceDeg * kPi / 180 *
                                    std::sin(2 * kPi * b.timeS / motion.glancePeriodS + glancePhase)
                              : 0.0;
    const double pitch =
        pitchMid + pitchSwing * std::sin(2 * kPi * b.timeS / motion.nodPeriodS + nodPhase);
    WalkHeadPose pose;
    pose.timeS = b.timeS;
    pose.walkedM = b.walkedM;
    pose.floorMesh = b.floor;
    pose.truth = worldFromMesh * meshFromRig(eyeOf(b), b.headingRad + glance, pitch);
    const Vec3d head = pose.truth.topRightCorner<3, 1>();
    if (!tracking.step(head, b.timeS, b.walkedM, out.jumps)) continue;
    pose.reported = tracking.world * pose.truth;
    out.poses.push_back(pose);
  }
  return out;
}

}  // namespace plumb
