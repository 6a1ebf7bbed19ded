#pragma once
// Markers and geometry together (issue: fallback registration). The marker pose is a start
// the geometry refines: multi-scale ICP of the scan against the marker's workspace from the
// marker pose corrects what a code seen at an angle gets wrong (mostly pitch, which moves
// content far away vertically). And where geometry alone is ambiguous (a room that looks the
// same turned, rooms alike), the marker says which candidate is right.

#include <string>

#include "headset/markers/MarkerPose.h"
#include "headset/pack/Pack.h"
#include "headset/registration/Registration.h"

namespace plumb {

enum class PoseMethod { None, Geometry, Markers, Hybrid };
const char* poseMethodName(PoseMethod method);  ///< "none", "geometry", "markers", "hybrid"

struct HybridOptions {
  double correctionM = 0.30;   ///< The geometry may move the marker pose this far,
  double correctionDeg = 6.0;  ///< and turn it this much; beyond, it is not trusted.
  double minFitness = 0.5;     ///< Of the refined pose, for the geometry to be trusted.
};

struct HybridPose {
  PoseMethod method = PoseMethod::None;
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  int workspace = -1;
  double fitness = 0;  ///< Of the scan at the pose, as registration measures it (0: not known).
  double inlierRmse = 0;
  std::string reason;  ///< What decided, in words.
};

/// The workspace the markers of `pose` are in (the first one not rejected that has one); -1
/// when none has.
int markerWorkspace(const std::vector<PackMarker>& markers, const MarkerPose& pose);

/// What of the pack the combination needs: the dense level of the room the pose is checked in.
struct HybridRoom {
  int workspace = -1;
  const PackLevel* base = nullptr;  ///< That workspace's base level (null: none to check).
  Vec3d origin = Vec3d::Zero();
  double baseM = 0.075;
};

/// Without a marker pose, the geometry's result (method geometry when registered, none
/// otherwise). With one, it is refined against `room` (see markerWorkspace).
HybridPose combineWithMarkers(const HybridRoom& room, const PreparedScan& scan,
                              const RegistrationResult& geometry, const MarkerPose& markers,
                              const RegistrationOptions& options = {},
                              const HybridOptions& hybrid = {});

/// The same with the whole pack in memory (its base levels included).
HybridPose combineWithMarkers(const Pack& pack, const PreparedScan& scan,
                              const RegistrationResult& geometry, const MarkerPose& markers,
                              const RegistrationOptions& options = {},
                              const HybridOptions& hybrid = {});

}  // namespace plumb
