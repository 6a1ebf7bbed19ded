#include "core/MarkerReplay.h"

#include <QJsonArray>

#include "desktop/markers/MarkerDetector.h"
#include "headset/capture/PvStream.h"

namespace plumb {

MarkerReplay replayMarkers(const QString& sessionFolder, const std::vector<PackMarker>& markers,
                           const Progress& progress) {
  MarkerReplay out;
  const std::string folder = sessionFolder.toStdString();
  const std::optional<PvStream> stream = readPvStream(folder);
  QJsonArray detections;
  if (stream && !markers.empty()) {
    out.pvFrames = stream->frames.size();
    progress.update("reading PV frames", 0.0);
    const std::vector<std::vector<std::uint8_t>> frames = readPvFramesGrey(folder, *stream);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      progress.update("finding markers in PV frames", double(i) / double(frames.size()));
      GreyImage image{stream->width, stream->height, frames[i]};
      const PinholeCamera camera{stream->frames[i].fx, stream->frames[i].fy, stream->cx,
                                 stream->cy};
      for (const MarkerDetection& d :
           detectMarkers(image, camera, stream->cvCameraToWorld(i), markers)) {
        out.detections.push_back(d);
        detections.append(QJsonObject{{"frame", double(i)},
                                      {"timestamp", QString::number(stream->frames[i].timestamp)},
                                      {"id", QString::fromStdString(d.id)},
                                      {"T_world_from_code", rowMajor(d.T_world_from_code)}});
      }
    }
    out.pose = poseFromMarkers(markers, out.detections);
    if (stream->deviceQrPose && !out.detections.empty())
      out.toDevice = poseError(out.detections.front().T_world_from_code, *stream->deviceQrPose,
                               Vec3d::Zero());  // at the code's centre
  }
  QJsonArray residuals;
  for (const MarkerResidual& r : out.pose.residuals)
    residuals.append(QJsonObject{{"id", QString::fromStdString(r.id)},
                                 {"residualM", r.residualM},
                                 {"rejected", r.rejected}});
  out.summary = QJsonObject{
      {"pvFrames", double(out.pvFrames)}, {"detections", detections},
      {"found", out.pose.found},          {"markersUsed", out.pose.used},
      {"residuals", residuals},           {"reason", QString::fromStdString(out.pose.reason)}};
  if (out.pose.found)
    out.summary.insert(QStringLiteral("T_bim_from_world"), rowMajor(out.pose.T_bim_from_world));
  if (out.toDevice)
    out.summary.insert(QStringLiteral("toDevice"),
                       QJsonObject{{"translationM", out.toDevice->translationM},
                                   {"rotationDeg", out.toDevice->rotationDeg}});
  return out;
}

}  // namespace plumb
