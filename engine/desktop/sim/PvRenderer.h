#pragma once
// The HoloLens 2 photo/video (PV) camera, simulated: a grey image of what the camera sees,
// the printed QR markers included, with the optics' blur and the sensor's noise, so that
// marker detection can be run and checked against a known pose.
//
// Camera frame: OpenCV's (x right, y down, z forward). The scene is ray cast (Embree) for
// occlusion and shading; markers are printed paper on their surfaces (white paper, black
// modules, a quiet zone of 4 modules).

#include <cstdint>
#include <vector>

#include "desktop/markers/QrCode.h"
#include "desktop/raycast/RayScene.h"
#include "headset/markers/MarkerPose.h"

namespace plumb {

struct PvCamera {
  int width = 1280, height = 720;
  PinholeCamera intrinsics{1000, 1000, 640, 360};  ///< About 65 degrees across.
};

struct PvRenderOptions {
  int supersample = 3;       ///< Rays per pixel along each axis (anti-aliasing).
  double blurSigmaPx = 0.9;  ///< Optics and focus: Gaussian blur, pixels.
  double noiseGrey = 2.5;    ///< Sensor noise, grey levels (of 255), one sigma.
  std::uint64_t seed = 1;
};

/// The camera of someone looking at `marker`'s centre from `distanceM` away, turned
/// `angleDeg` about the vertical from the code's normal (positive: to the code's left as one
/// faces it), level (OpenCV axes, BIM frame).
Eigen::Matrix4d pvCameraFacing(const PackMarker& marker, double distanceM, double angleDeg);

/// `scene` (mesh frame: BIM minus `origin`) may be null: the markers then hang in front of a
/// grey background. `T_bim_from_camera` places the camera.
GreyImage renderPvFrame(const RayScene* scene, const Vec3d& origin,
                        const std::vector<PackMarker>& markers,
                        const Eigen::Matrix4d& T_bim_from_camera, const PvCamera& camera,
                        const PvRenderOptions& options = {});

/// Someone in the headset's world (`T_bim_from_world`) looks at `looked` from `distanceM`
/// and `angleDeg` (see pvCameraFacing): the PV frame rendered with every marker of
/// `markers`, and what replay's detection makes of it, in the world frame.
struct MarkerSighting {
  bool inSight = true;  ///< The line from the camera to the code's centre is clear.
  GreyImage frame;
  Eigen::Matrix4d T_world_from_camera = Eigen::Matrix4d::Identity();
  std::vector<MarkerDetection> detections;
};
MarkerSighting sightMarker(const RayScene* scene, const Vec3d& origin,
                           const std::vector<PackMarker>& markers, const PackMarker& looked,
                           const Eigen::Matrix4d& T_bim_from_world, double distanceM,
                           double angleDeg, const PvCamera& camera = {},
                           const PvRenderOptions& options = {});

}  // namespace plumb
