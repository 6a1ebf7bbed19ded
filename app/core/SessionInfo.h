#pragma once
// `plumb session info` as a function: what a recorded session holds and what was recovered
// from it (a recording or log cut short by a headset that died mid-session).

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <optional>
#include <string>

#include "headset/common/Progress.h"
#include "headset/session/SessionLog.h"

namespace plumb {

/// The last successful registration a session's log records (as the headset recorded it).
struct RecordedRegistration {
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  std::string time, method, workspaceName;
};
/// Reads the folder's log; nullopt when there is no log or no successful registration in it.
std::optional<RecordedRegistration> recordedRegistration(const QString& folder);
std::optional<RecordedRegistration> recordedRegistration(const SessionLog& log);

/// Frames, duration, poses, path length, log records by type, and every warning of the
/// readers. Throws Error when the folder holds no readable recording.
QJsonObject sessionInfo(const QString& folder, const Progress& progress = {});

}  // namespace plumb
