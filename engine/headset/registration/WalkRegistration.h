#pragma once
// Registration along a walk through many rooms (one recording, read frame by frame): the first
// registration is kidnapped, on the turn where the walk starts; then the engine follows the
// headset's tracking and registers again, near the pose it has, every few metres, on entering
// another room and after tracking broke (WalkOdometry.h). Each re-registration fuses only the
// last few seconds since the last break, and searches near the last pose moved by the tracking
// since, within what tracking may have drifted (PriorSearch.h): cheap, and it tells twin rooms
// apart by where the wearer came from.
//
// Tracking's drift grows smoothly with the distance walked, so the registrations of a stretch
// (between breaks) lie on a trend (DriftTrend.h): it gives the pose between registrations and
// the prior of the next. A view off the trend, and every first view, is held until a second
// view agrees with it.
//
// The answer is a piecewise pose over the stretches: `live`, what the headset shows as the
// wearer walks (the trend of the registrations so far, from the first on), and `review`, the
// trend of the registrations on both sides of each frame. A re-registration the geometry
// refuses keeps the pose the walk has and says why; after a break, or after refusals in a row,
// the next one is kidnapped.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "headset/capture/RecordingReader.h"
#include "headset/capture/ScanFusion.h"
#include "headset/common/Progress.h"
#include "headset/registration/DriftTrend.h"
#include "headset/registration/Registration.h"
#include "headset/registration/WalkOdometry.h"

namespace plumb {

struct WalkTrackingOptions {
  OdometryOptions odometry;
  /// The first registration fuses the walk's start until the head has walked startWalkM or
  /// for startWindowS, whichever comes first (the turn a wearer makes before walking off).
  double startWindowS = 12.0;
  double startWalkM = 1.5;
  /// A re-registration fuses the frames of the last windowS seconds since the last break, and
  /// waits for minWindowS of them after a break.
  double windowS = 3.0;
  double minWindowS = 1.5;
  /// No window spans more walking than this (tracking's drift smears what it spans).
  double windowM = 3.0;
  double everyM = 2.0;  ///< Register again after this much walking.
  /// The prior: within baseRadiusM + driftShare x the distance walked since the last pose
  /// (1.3 % is tracking's drift without world locking, FIELD-FACTS.md), and baseHeadingDeg +
  /// headingDegPerM x that distance.
  float baseRadiusM = 0.2f;
  double driftShare = 0.015;
  float baseHeadingDeg = 3.0f;
  double headingDegPerM = 0.05;
  /// After a break: a jump of up to a metre and ten degrees.
  float breakRadiusM = 1.5f;
  float breakHeadingDeg = 12.0f;
  int refusalsBeforeKidnapped = 2;  ///< In a row: then search the whole pack again.
  DriftTrendOptions trend;
  /// A registration near the walk's pose that puts the headset further than gateM (plus
  /// gateShare x the walk since the trend's last registration) or gateDeg from the trend is
  /// held until a second view agrees with it within gateM (plus driftShare x the walk between
  /// them), as after a break, where there is no trend. The trend follows the drift, so what it
  /// misses grows slower than the drift itself; a partial view can slide further.
  double gateM = 0.04;
  double gateShare = 0.005;
  double gateDeg = 1.0;
  /// False: the baseline, one registration at the start and then tracking alone.
  bool reregister = true;
};

/// One registration along the walk.
struct WalkAttempt {
  std::size_t frame = 0;  ///< The window's last frame; an accepted pose holds from it on.
  std::size_t firstFrame = 0;
  std::uint64_t timestamp = 0;
  std::string why;  ///< "the walk's start", "walked 2.0 m", "entered A102 Living Room", ...
  bool kidnapped = false;
  bool accepted = false;
  RegistrationStatus status = RegistrationStatus::Failed;
  std::string reason;  ///< Why refused, for the wearer.
  int workspace = -1;
  std::string workspaceName;
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  double fitness = 0, inlierRmse = 0;
  double score = 0, coverage = 0, firmness = 0;  ///< RegistrationResult's.
  double movedM = 0, turnedDeg = 0;              ///< From the prior (what tracking drifted).
  double walkedM = 0;                            ///< Along the walk, at `frame`.
  /// Where along the walk the pose holds best: the window's middle (tracking drifts across
  /// the window; the fit is to all of it).
  double anchorWalkedM = 0;
  double seconds = 0;  ///< Fusion, preparation and search.
  double fuseSeconds = 0, prepareSeconds = 0;
};

/// A stretch of the walk from an accepted registration to the next, a break or the end: the
/// pose it starts with (the live pose follows the trend within it).
struct WalkSegment {
  std::size_t firstFrame = 0, lastFrame = 0;
  std::size_t attempt = 0;  ///< The registration it comes from.
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  /// How far tracking may have drifted by its end: driftShare x the distance walked in it.
  double driftBoundM = 0;
};

struct WalkRoomVisit {
  int workspace = -1;
  std::string name;
  std::size_t frame = 0;  ///< The first frame the walk's pose puts in it.
  std::uint64_t timestamp = 0;
};

struct WalkRegistration {
  WalkOdometry odometry;
  std::vector<WalkAttempt> attempts;
  std::vector<WalkSegment> segments;
  std::vector<WalkRoomVisit> rooms;  ///< In the order entered.
  double seconds = 0;
  DriftTrendOptions trend;
  std::vector<Eigen::Matrix4d> livePoses;  ///< Per frame, where hasLivePose.
  std::vector<std::uint8_t> hasLivePose;

  /// The pose the headset shows at `frame` (none before the first registration, or after a
  /// break until the next).
  std::optional<Eigen::Matrix4d> live(std::size_t frame) const;
  /// The pose for reviewing `frame`: the trend of its stretch's accepted registrations on both
  /// sides of it. None in a stretch with no accepted registration.
  std::optional<Eigen::Matrix4d> review(std::size_t frame) const;
  std::size_t accepted() const;
};

/// Registers the walk `reader` holds against `model`. `options` are the registration's: its
/// prior's workspaces and near room are where the walk starts (the kidnapped searches take
/// them; the searches near the walk's pose search where the walk is). `fusion` fuses each
/// window. Reports "registering the
/// walk" per frame and throws Error(Cancelled) when `progress` is cancelled.
WalkRegistration registerWalk(const RecordingReader& reader, const RegistrationModel& model,
                              const RegistrationOptions& options,
                              const WalkTrackingOptions& walk = {},
                              const FusionOptions& fusion = {}, const Progress& progress = {});

}  // namespace plumb
