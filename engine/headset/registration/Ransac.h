#pragma once
// Gravity-aware RANSAC on feature correspondences (METHOD.md section 4, one stage).
//
// The headset's world frame is gravity-aligned (WinRT, Y up) and so is the BIM frame (Z up),
// so once the scan is levelled (see levelFromWorld) the unknown pose has four degrees of
// freedom: a rotation about the vertical and a translation. Two correspondences fix it, against
// three for a general rigid pose, which cuts the iterations needed for a given inlier ratio by
// the inlier ratio itself, and no sample can propose a tilted floor.
//
// Speed without losing robustness: samples are checked before solving (edge lengths within
// `edgeLengthRatio`, equal height differences, normals that agree once rotated); hypotheses are
// scored on a fixed random order of correspondences and abandoned as soon as they cannot beat
// the best; iterations run in fixed blocks on threads, each block with its own random stream,
// so the same seed gives the same result at any thread count.

#include <cstdint>
#include <vector>

#include "headset/geometry/PointCloud.h"
#include "headset/registration/PoseSeparation.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {

struct Correspondence {
  std::uint32_t source;  ///< Index into the scan cloud.
  std::uint32_t target;  ///< Index into the model cloud.
};

/// A pose about the vertical: p' = Rz(yaw) p + translation.
struct YawPose {
  float yawRad = 0;
  Vec3f translation = Vec3f::Zero();
  Eigen::Matrix4f matrix() const;
  Vec3f apply(const Vec3f& p) const;
};

/// The heading and translation of `m` (a rotation about Z and a translation).
YawPose yawPoseOf(const Eigen::Matrix4f& m);

struct RansacOptions {
  int iterations = 10000;
  float inlierDistanceM = 0.45f;    ///< Correspondence inlier threshold (1.5 x voxel).
  float edgeLengthRatio = 0.9f;     ///< Open3D's edge-length checker similarity.
  float normalAgreementCos = 0.5f;  ///< cos of the largest angle between matched normals.
  /// When two hypotheses are distinct (RegistrationOptions::distinctPose), compared where
  /// they put `headset` (the headset's place in the source frame): the runner-up must be
  /// distinct from the best, and verifyHypotheses skips those that are not distinct from one
  /// it has judged.
  PoseSeparation distinct;
  Vec3f headset = Vec3f::Zero();
  std::uint64_t seed = 1;
};

struct RansacHypothesis {
  YawPose pose;
  std::uint32_t inliers = 0;  ///< Consistent correspondences.
};

struct RansacResult {
  RansacHypothesis best;
  /// The best hypothesis distinct from `best` (another pose in the same room: a symmetry, or a
  /// slide along a featureless corridor); inliers 0 when none was found.
  RansacHypothesis runnerUp;
  std::uint64_t hypothesesScored = 0;  ///< Samples that passed the checks.
  /// Every hypothesis kept (the best per block and per yaw bin), most inliers first.
  std::vector<RansacHypothesis> ranked;
};

/// `source`/`target` points and normals are in the scan frame and the model frame.
RansacResult ransacYaw(const std::vector<Vec3f>& sourcePoints,
                       const std::vector<Vec3f>& sourceNormals,
                       const std::vector<Vec3f>& targetPoints,
                       const std::vector<Vec3f>& targetNormals,
                       const std::vector<Correspondence>& correspondences,
                       const RansacOptions& options);

/// True when the poses are distinct under `separation`, compared where they put `at` (see
/// PoseSeparation.h).
bool distinctPoses(const YawPose& a, const YawPose& b, const PoseSeparation& separation,
                   const Vec3f& at);

struct VerifiedPoses {
  YawPose best;
  YawPose runnerUp;  ///< Distinct from best (options.distinct), when hasRunnerUp.
  bool hasRunnerUp = false;
};

/// RANSAC's `count` leading hypotheses (result.ranked, near-duplicates skipped), each refined
/// by refineYawPose, judged by how many of `verifyPoints` (scan points) they lay within
/// `distanceM` of a model point in `modelGrid`: the cloud's fitness, Open3D's criterion. Where
/// few correspondences are right, a wrong pose can gather as many consistent ones by chance,
/// but it does not lay the scan on the model. The runner-up is RANSAC's own: its best when
/// that lost, otherwise its best distinct pose.
VerifiedPoses verifyHypotheses(const RansacResult& result, const std::vector<Vec3f>& sourcePoints,
                               const std::vector<Vec3f>& targetPoints,
                               const std::vector<Correspondence>& correspondences,
                               const std::vector<Vec3f>& verifyPoints, const RadiusGrid& modelGrid,
                               float distanceM, int count, const RansacOptions& options);

/// Least-squares yaw pose of the correspondences consistent with `pose` (within `distanceM`).
YawPose refineYawPose(const std::vector<Vec3f>& sourcePoints,
                      const std::vector<Vec3f>& targetPoints,
                      const std::vector<Correspondence>& correspondences, const YawPose& pose,
                      float distanceM);

}  // namespace plumb
