#pragma once
// When two poses are the same pose: the one rule that registration uses to tell a distinct
// alternative (a symmetric turn, a slide along a corridor) from a near-duplicate of a pose it
// already has, in RANSAC's kept hypotheses, in their verification and among the refined
// same-room alternatives.
//
// Poses are compared where the headset is, not at the origin of the scan's frame: a HoloLens
// world origin is where the app started and may be tens of metres away, where a tenth of a
// degree already moves a point by centimetres.

#include "headset/geometry/PointCloud.h"

namespace plumb {

/// Two poses are distinct when they put the headset more than `translationM` apart, or when
/// the rotation between them is more than `rotationRad`.
struct PoseSeparation {
  float translationM = 0.25f;
  float rotationRad = 0.1f;
};

/// True when `a` and `b` (rigid 4x4, column vectors, source -> target) are distinct under
/// `separation`, comparing where they put `at` (the headset's place in the source frame).
bool distinctPoses(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b,
                   const PoseSeparation& separation, const Vec3f& at = Vec3f::Zero());

}  // namespace plumb
