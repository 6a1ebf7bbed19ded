#include "core/SessionInfo.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include "headset/capture/RecordingReader.h"
#include "headset/session/SessionLog.h"

namespace plumb {

std::optional<RecordedRegistration> recordedRegistration(const QString& folder) {
  const QString logPath = QDir(folder).filePath(QString::fromLatin1(kSessionLogName));
  if (!QFileInfo::exists(logPath)) return std::nullopt;
  return recordedRegistration(readSessionLog(logPath.toStdString()));
}

std::optional<RecordedRegistration> recordedRegistration(const SessionLog& log) {
  for (auto it = log.records.rbegin(); it != log.records.rend(); ++it) {
    const nlohmann::json& rec = *it;
    if (rec.value("type", "") != "registration" || rec.value("status", "") != "registered" ||
        !rec.contains("T_bim_from_world") || !rec["T_bim_from_world"].is_array() ||
        rec["T_bim_from_world"].size() != 16)
      continue;
    RecordedRegistration r;
    for (std::size_t k = 0; k < 16; ++k) {
      if (!rec["T_bim_from_world"][k].is_number()) return std::nullopt;
      r.T_bim_from_world(int(k / 4), int(k % 4)) = rec["T_bim_from_world"][k].get<double>();
    }
    r.time = rec.value("time", "");
    r.method = rec.value("method", "");
    r.workspaceName = rec.value("workspaceName", "");
    return r;
  }
  return std::nullopt;
}

QJsonObject sessionInfo(const QString& folder, const Progress& progress) {
  // The poses and timestamps only: no depth image is read.
  progress.update("reading recording", 0.0);
  const RecordingReader recording(folder.toStdString());
  const std::size_t frames = recording.frameCount();
  QJsonObject out;
  out.insert(QStringLiteral("folder"), folder);
  out.insert(QStringLiteral("frames"), double(frames));
  out.insert(QStringLiteral("skippedFrames"), double(recording.skippedFrames()));
  double pathM = 0;
  for (std::size_t i = 1; i < frames; ++i)
    pathM += (recording.rig2world(i).topRightCorner<3, 1>() -
              recording.rig2world(i - 1).topRightCorner<3, 1>())
                 .norm();
  const double seconds =
      frames > 1 ? double(recording.timestamp(frames - 1) - recording.timestamp(0)) / 1e7
                 : 0.0;  // FILETIME: 100 ns units
  out.insert(QStringLiteral("durationS"), seconds);
  out.insert(QStringLiteral("poses"), double(frames));
  out.insert(QStringLiteral("headPathM"), pathM);
  QJsonArray warnings;
  for (const std::string& w : recording.warnings()) warnings.append(QString::fromStdString(w));
  const QString logPath = QDir(folder).filePath(QString::fromLatin1(kSessionLogName));
  QJsonObject log;
  if (QFileInfo::exists(logPath)) {
    const SessionLog read = readSessionLog(logPath.toStdString());
    QJsonObject byType;
    for (const nlohmann::json& r : read.records) {
      const QString type = QString::fromStdString(r.value("type", "?"));
      byType.insert(type, byType.value(type).toInt() + 1);
    }
    log.insert(QStringLiteral("records"), double(read.records.size()));
    log.insert(QStringLiteral("byType"), byType);
    log.insert(QStringLiteral("bytesLost"), double(read.bytesLost));
    if (!read.lost.empty())
      warnings.append(QStringLiteral("%1: %2").arg(QString::fromLatin1(kSessionLogName),
                                                   QString::fromStdString(read.lost)));
  }
  out.insert(QStringLiteral("log"), log);
  out.insert(QStringLiteral("warnings"), warnings);
  out.insert(QStringLiteral("complete"), warnings.isEmpty());
  return out;
}

}  // namespace plumb
