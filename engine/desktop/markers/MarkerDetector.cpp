#include "desktop/markers/MarkerDetector.h"

namespace plumb {

std::vector<MarkerDetection> detectMarkers(const GreyImage& frame, const PinholeCamera& camera,
                                           const Eigen::Matrix4d& T_world_from_camera,
                                           const std::vector<PackMarker>& markers) {
  std::vector<MarkerDetection> out;
  for (const FoundQr& code : detectQrCodes(frame)) {
    const PackMarker* marker = nullptr;
    for (const PackMarker& m : markers)
      if (m.id == code.text) marker = &m;
    if (!marker) continue;
    const std::optional<Eigen::Matrix4d> cameraFromCode =
        codePoseInCamera(code, marker->sizeM, camera, &frame);
    if (!cameraFromCode) continue;
    out.push_back({marker->id, T_world_from_camera * *cameraFromCode});
  }
  return out;
}

}  // namespace plumb
