#pragma once
// A walk's poses refined for its review (METHOD.md section 6). Along the walk the review pose
// (WalkRegistration::review) is the trend of the registrations the geometry accepted; between
// them it is a few centimetres off, more than a wall's tolerance (DIN 18202: 12-24 mm). The
// review needs every frame's pose right, and it is made after the walk, with time to spare:
//
// - the walk is cut into windows (up to ten seconds of frames in one stretch between tracking
//   breaks); each window's frames are fused in their review poses and aligned by
//   robust point-to-plane ICP to the inner shells of the rooms around it, from where the review
//   pose has them. The alignment is not a registration (it is not scored, nor accepted or
//   refused): it is a measurement of the review pose's error there, with its information (what
//   the window's surfaces fix: a corridor's two walls fix nothing along it);
// - the corrections, a small turn about the vertical and a shift, are fitted along the walk as
//   a function of the distance walked (knots every metre, linear between them), each window
//   weighted by its information, the knots held near no correction (the closer to a
//   registration the walk accepted, the more firmly), and the corrected pose
//   changing from knot to knot by no more than tracking drifts (between breaks). A window that
//   disagrees with the fit by far more than its information allows (an alignment that slid to
//   another surface) is weighed down and the fit made again. So a wall built off its design pulls
//   one window along its normal while the windows around it, seeing other walls, hold the fit.
//
// Only frames with a review pose are refined; a stretch without any has none still.

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "headset/capture/RecordingReader.h"
#include "headset/capture/ScanFusion.h"
#include "headset/common/Progress.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/WalkRegistration.h"

namespace plumb {

struct WalkRefinementOptions {
  /// A window spans at most this long and this many frames: long enough to see more than the
  /// wall ahead (2 s windows were led by one wall built off, 20 s ones smeared the drift;
  /// chosen on training walks, README).
  double windowS = 10.0;
  std::size_t windowFrames = 50;
  std::size_t sourcePoints = 6000;  ///< A window's points aligned (evenly thinned).
  /// The alignment's radii (metres), from the review pose's error (a few centimetres, up to
  /// ten) down, and its Geman-McClure scale.
  std::vector<float> radiiM = {0.20f, 0.10f, 0.05f};
  int iterationsPerRadius = 10;
  float robustScaleM = 0.03f;
  /// A pair's residual, with the correlation of neighbouring points: its information is the
  /// alignment's normal matrix over this squared.
  double pairSigmaM = 0.03;
  /// What a window's alignment may be off by that its surfaces cannot tell (a wall built off
  /// its design, clutter), added to its covariance (1 sigma).
  double biasM = 0.015;
  double biasDeg = 0.2;
  double minPairedShare = 0.3;  ///< A window with fewer of its points paired is not used.
  /// An alignment that moves further than this, or turns more, slid: not used.
  double maxCorrectionM = 0.15;
  double maxCorrectionDeg = 2.0;
  double knotM = 1.0;  ///< Knots of the correction along the distance walked.
  /// A knot's correction is held within what the review pose may be off there (1 sigma):
  /// priorM + priorShare x the walk to the nearest registration the walk accepted (where the
  /// review pose is a registration's, it is within a centimetre or two), and priorDeg +
  /// priorDegPerM x that walk; at most priorMaxM and priorMaxDeg.
  double priorM = 0.01;
  double priorShare = 0.015;
  double priorMaxM = 0.10;
  double priorDeg = 0.1;
  double priorDegPerM = 0.05;
  double priorMaxDeg = 1.0;
  /// Between neighbouring knots the true pose changes by tracking's drift alone: within
  /// driftShare of the distance (1 sigma; 1.3 % is tracking without world locking,
  /// FIELD-FACTS.md) and driftDegPerM.
  double driftShare = 0.015;
  double driftDegPerM = 0.1;
  double outlierSigmas = 3.0;  ///< Beyond this Mahalanobis distance a window is weighed down.
  int reweightings = 3;
  /// The rooms aligned to: those whose bounds, grown by this, hold a head position of the walk.
  float roomMarginM = 1.0f;
};

struct RefinedWalk {
  std::vector<Eigen::Matrix4d> poses;  ///< Per frame, T_bim_from_world, where hasPose.
  std::vector<std::uint8_t> hasPose;
  std::size_t windows = 0;       ///< Aligned.
  std::size_t windowsUsed = 0;   ///< Of those, in the fit (paired enough, did not slide).
  double medianCorrectionM = 0;  ///< At the head, over the frames refined.
  std::optional<Eigen::Matrix4d> at(std::size_t frame) const;
};

/// Refines the review poses of `walk` (registered from `reader` against the pack in `packFile`).
/// Reports "refining the walk's poses" per window and throws Error(Cancelled) when `progress` is
/// cancelled.
RefinedWalk refineWalk(const RecordingReader& reader, const PackFile& packFile,
                       const WalkRegistration& walk, const FusionOptions& fusion = {},
                       const WalkRefinementOptions& options = {}, const Progress& progress = {});

}  // namespace plumb
