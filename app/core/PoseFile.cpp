#include "core/PoseFile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>

#include <Eigen/LU>

#include "headset/common/Error.h"

namespace plumb {

std::optional<Eigen::Matrix4d> poseFromJson(const QJsonObject& json, std::string* problem) {
  const auto fail = [&](const char* why) -> std::optional<Eigen::Matrix4d> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  const QJsonValue value = json.value(QStringLiteral("T_bim_from_world"));
  if (!value.isArray()) return fail("it has no \"T_bim_from_world\" array");
  const QJsonArray a = value.toArray();
  if (a.size() != 16) return fail("\"T_bim_from_world\" needs 16 numbers, row-major");
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) {
    if (!a[k].isDouble() || !std::isfinite(a[k].toDouble()))
      return fail("\"T_bim_from_world\" holds something other than a finite number");
    m(k / 4, k % 4) = a[k].toDouble();
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-3 || r.determinant() < 0)
    return fail("\"T_bim_from_world\" is not a rotation and a translation (metres, no scale)");
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    return fail("the last row of \"T_bim_from_world\" must be 0 0 0 1");
  return m;
}

Eigen::Matrix4d readPoseFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw Error(ErrorCode::FileNotFound, path.toStdString(), "cannot read the pose file");
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
  if (parse.error != QJsonParseError::NoError || !doc.isObject())
    throw Error(ErrorCode::InvalidArgument, path.toStdString(),
                "the pose file '" + path.toStdString() + "' is not a JSON object");
  std::string problem;
  const std::optional<Eigen::Matrix4d> pose = poseFromJson(doc.object(), &problem);
  if (!pose)
    throw Error(ErrorCode::InvalidArgument, path.toStdString(),
                "the pose file '" + path.toStdString() + "': " + problem);
  return *pose;
}

}  // namespace plumb
