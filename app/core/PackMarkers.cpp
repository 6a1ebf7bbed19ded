#include "core/PackMarkers.h"

#include <QJsonObject>

#include "core/RegisterJob.h"
#include "desktop/pack/PackWriter.h"
#include "headset/pack/PackReader.h"

namespace plumb {

std::string rewritePackMarkers(const QString& path, const std::vector<PackMarker>& markers) {
  Pack pack = readPackFile(path.toStdString());
  pack.markers = markers;
  try {
    return writePackFile(pack, path.toStdString());
  } catch (const Error& e) {
    if (e.path().empty()) throw Error(e.code(), path.toStdString(), e.detail());
    throw;
  }
}

std::string markerSizeAdvice(double sizeM) {
  if (sizeM < kRecommendedMarkerMinM)
    return "codes under 10 cm are detected only from close by (0.15 to 0.5 m); 10 to 25 cm "
           "is recommended";
  if (sizeM > kRecommendedMarkerMaxM)
    return "codes over 25 cm are more than the HoloLens needs; 10 to 25 cm is recommended";
  return {};
}

QJsonArray markersJson(const Pack& pack) {
  QJsonArray out;
  for (const PackMarker& m : pack.markers) {
    const PackElement& e = pack.elements[m.element];
    const Vec3d c = m.centreBim();
    const Vec3d facing = -m.T_bim_from_marker.block<3, 1>(0, 2);
    QJsonObject marker{
        {"id", QString::fromStdString(m.id)},
        {"element", QJsonObject{{"globalId", QString::fromStdString(e.globalId)},
                                {"type", QString::fromStdString(e.type)},
                                {"name", QString::fromStdString(e.name)},
                                {"storey", QString::fromStdString(e.storey)}}},
        {"workspace", m.workspace},
        {"room", m.workspace >= 0 && std::size_t(m.workspace) < pack.workspaces.size()
                     ? QString::fromStdString(pack.workspaces[std::size_t(m.workspace)].name)
                     : QString()},
        {"sizeM", m.sizeM},
        {"centre", QJsonArray{c.x(), c.y(), c.z()}},
        {"facing", QJsonArray{facing.x(), facing.y(), facing.z()}},
        {"T_bim_from_marker", rowMajor(m.T_bim_from_marker)}};
    const std::string advice = markerSizeAdvice(m.sizeM);
    if (!advice.empty()) marker.insert(QStringLiteral("advice"), QString::fromStdString(advice));
    out.append(marker);
  }
  return out;
}

}  // namespace plumb
