#pragma once
// `plumb session info` as a function: what a recorded session holds and what was recovered
// from it (a recording or log cut short by a headset that died mid-session).

#include <QJsonObject>
#include <QString>

#include "headset/common/Progress.h"

namespace plumb {

/// Frames, duration, poses, path length, log records by type, and every warning of the
/// readers. Throws Error when the folder holds no readable recording.
QJsonObject sessionInfo(const QString& folder, const Progress& progress = {});

}  // namespace plumb
