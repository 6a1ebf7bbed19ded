#pragma once
// A pose given in a file: JSON with "T_bim_from_world", 16 numbers, row-major (the form results
// and truth.json write). `plumb review --pose-file` reviews a session in such a pose, set by
// hand or taken from another tool.

#include <QJsonObject>
#include <QString>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace plumb {

/// The rigid pose under "T_bim_from_world" in `json`, or none with `problem` saying why (not
/// there, not 16 numbers, not a rotation and translation).
std::optional<Eigen::Matrix4d> poseFromJson(const QJsonObject& json, std::string* problem);

/// The pose in the file at `path`. Error(FileNotFound) when it cannot be read,
/// Error(InvalidArgument) naming the file and the problem otherwise.
Eigen::Matrix4d readPoseFile(const QString& path);

}  // namespace plumb
