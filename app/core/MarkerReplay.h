#pragma once
// A recorded session's markers, checked offline: every PV frame of the session searched for
// the pack's codes (OpenCV, as desktop/markers), each detection placed in the headset's world
// frame by its frame's camera pose, the pose they give together, and how it compares with the
// pose the device's own QR API reported ("<dt>_qrcode.txt").

#include <QJsonObject>
#include <QString>
#include <optional>
#include <vector>

#include "core/RegisterJob.h"
#include "headset/common/Progress.h"
#include "headset/markers/MarkerPose.h"

namespace plumb {

struct MarkerReplay {
  std::size_t pvFrames = 0;  ///< 0: the session has no PV stream.
  std::vector<MarkerDetection> detections;
  MarkerPose pose;
  /// The first detection against the device's report of the code, when the session has one.
  std::optional<PoseError> toDevice;
  QJsonObject summary;
};

/// Throws Error naming the file for a damaged PV stream.
MarkerReplay replayMarkers(const QString& sessionFolder, const std::vector<PackMarker>& markers,
                           const Progress& progress = {});

}  // namespace plumb
