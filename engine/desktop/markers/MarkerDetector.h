#pragma once
// Replay's marker detection (what the HoloLens QR API does on the device): the codes found in
// a PV frame, decoded, their poses from PnP (IPPE_SQUARE) with the printed size the pack
// gives, placed in the headset's world frame by the frame's camera pose.

#include <vector>

#include "desktop/markers/QrCode.h"
#include "headset/markers/MarkerPose.h"

namespace plumb {

/// `T_world_from_camera` in OpenCV's camera convention (x right, y down, z forward). Codes
/// whose text is not a marker of `markers` are left out (their size is unknown).
std::vector<MarkerDetection> detectMarkers(const GreyImage& frame, const PinholeCamera& camera,
                                           const Eigen::Matrix4d& T_world_from_camera,
                                           const std::vector<PackMarker>& markers);

}  // namespace plumb
