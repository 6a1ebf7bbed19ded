#pragma once
// The headset's pose from QR markers it sees (METHOD.md section 7, fallback 1): each
// detection is the code's frame in the headset's world frame, as the HoloLens QR API gives it
// (or as replay computes it by PnP from a PV frame). One marker gives T_bim_from_world
// directly; several are combined by least squares over their corners, with a residual per
// marker, and a marker that disagrees with the others (moved since it was surveyed, stuck on
// the wrong wall) is rejected.

#include <optional>
#include <string>
#include <vector>

#include "headset/markers/Marker.h"

namespace plumb {

struct MarkerDetection {
  std::string id;
  Eigen::Matrix4d T_world_from_code = Eigen::Matrix4d::Identity();
};

struct MarkerResidual {
  std::string id;
  double residualM = 0;  ///< RMS distance of its corners to where the pose puts them.
  bool rejected = false;
};

struct MarkerPoseOptions {
  double rejectM = 0.05;     ///< A marker further off than this (and than 3 x the
                             ///< median of the others) is rejected.
  double agreementM = 0.10;  ///< Two markers alone must agree within this.
};

struct MarkerPose {
  bool found = false;
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  std::vector<MarkerResidual> residuals;  ///< Per detection of a known marker.
  int used = 0;                           ///< Markers the pose rests on.
  std::string reason;                     ///< Why none was found, or what was rejected.
};

/// Detections of ids that are not in `markers` are ignored (named in `reason`). With two
/// markers that disagree, no pose is given: either could be the displaced one.
MarkerPose poseFromMarkers(const std::vector<PackMarker>& markers,
                           const std::vector<MarkerDetection>& detections,
                           const MarkerPoseOptions& options = {});

/// The rigid transform (no scale) that best maps `from` onto `to` in least squares (Kabsch).
Eigen::Matrix4d rigidFit(const std::vector<Vec3d>& from, const std::vector<Vec3d>& to);

}  // namespace plumb
