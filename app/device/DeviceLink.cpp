#include "device/DeviceLink.h"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <QTemporaryDir>
#include <QThread>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "device/DeviceError.h"
#include "headset/common/Error.h"
#include "headset/common/Sha256.h"
#include "headset/pack/PackReader.h"
#include "headset/session/SessionLog.h"
#include "headset/session/SessionManifest.h"

namespace plumb::device {
namespace {

using Kind = DeviceError::Kind;

// Runs `step`, again after a cut connection or a damaged transfer, up to `options.retries`
// more times with a growing pause; `attempts` counts every try.
template <typename Step>
auto withRetries(const LinkOptions& options, int& attempts, Step step) {
  double delay = options.retryDelaySeconds;
  for (int attempt = 0;; ++attempt) {
    ++attempts;
    try {
      return step();
    } catch (const DeviceError& e) {
      if (!e.retryable() || attempt >= options.retries) throw;
    }
    QThread::usleep(static_cast<unsigned long>(delay * 1e6));
    delay *= 2;
  }
}

void throwIfCancelled(const Progress& progress, const QString& what) {
  if (progress.cancelled())
    throw DeviceError(Kind::Cancelled, QStringLiteral("%1 cancelled by the user").arg(what));
}

std::string readWholeFile(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  if (!in) throw Error(ErrorCode::FileNotFound, path.toStdString(), "cannot open the pack");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

QString sessionFolder(const QString& session) {
  return QString::fromLatin1(kSessionsFolder) + QLatin1Char('\\') + session;
}

// One pack verdict of status.json as a key, to tell new verdicts from old ones.
QString verdictKey(const QJsonObject& v) {
  return v.value(QStringLiteral("at")).toString() + QLatin1Char('|') +
         v.value(QStringLiteral("file")).toString() + QLatin1Char('|') +
         v.value(QStringLiteral("sha256")).toString();
}

}  // namespace

QJsonObject headsetStatus(PortalClient& client, const LinkOptions& options) {
  int attempts = 0;
  const QByteArray bytes = withRetries(options, attempts, [&] {
    return client.downloadBytes(QString::fromLatin1(kStateFolder), QStringLiteral("status.json"));
  });
  QJsonParseError error{};
  const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
  if (!document.isObject())
    throw DeviceError(
        Kind::Verification,
        QStringLiteral("the headset's status.json is not readable (%1)").arg(error.errorString()));
  return document.object();
}

PushOutcome pushPack(PortalClient& client, const QString& packPath, const Progress& progress,
                     const LinkOptions& options) {
  progress.update("verifying pack", 0.0);
  // One read: the file's hash, and the whole pack verified (never push a damaged one).
  const std::string bytes = readWholeFile(packPath);
  const Pack pack = readPackBytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                                  packPath.toStdString());
  PushOutcome out;
  out.sha256 = QString::fromStdString(Sha256::toHex(Sha256::of(bytes.data(), bytes.size())));
  out.contentSha256 = QString::fromStdString(pack.contentSha256);
  out.bytes = qint64(bytes.size());
  const QString name = QFileInfo(packPath).fileName();
  const QString uploading = name + QStringLiteral(".uploading");
  const QString packs = QString::fromLatin1(kPacksFolder);

  for (int cycle = 0;; ++cycle) {
    QSet<QString> earlier;
    for (const QJsonValue v :
         headsetStatus(client, options).value(QStringLiteral("packs")).toArray())
      earlier.insert(verdictKey(v.toObject()));
    // Under a name the app ignores, then renamed: the app never sees a partial pack.
    try {
      withRetries(options, out.attempts,
                  [&] { client.upload(packs, uploading, packPath, progress); });
      throwIfCancelled(progress, QStringLiteral("the push of %1").arg(name));
    } catch (const DeviceError& e) {
      // Cancelled: what may have arrived is never renamed, so never activated; it goes.
      if (e.kind() == Kind::Cancelled) {
        try {
          client.remove(packs, uploading);
        } catch (const DeviceError&) {
        }
      }
      throw;
    }
    int steps = 0;
    withRetries(options, steps, [&] {
      try {
        client.remove(packs, name);
      } catch (const DeviceError& e) {
        if (e.kind() != Kind::NotFound) throw;
      }
    });
    withRetries(options, steps, [&] {
      try {
        client.rename(packs, uploading, name);
      } catch (const DeviceError& e) {
        // A rename whose answer was lost went through: the pack is there under its name.
        if (e.kind() != Kind::NotFound) throw;
        for (const PortalItem& item : client.list(packs))
          if (item.name == name && item.size == out.bytes) return;
        throw;
      }
    });

    progress.update("waiting for the headset to activate the pack", 1.0);
    QElapsedTimer waited;
    waited.start();
    bool damaged = false;
    while (!damaged) {
      const QJsonObject status = headsetStatus(client, options);
      const QJsonObject active = status.value(QStringLiteral("activePack")).toObject();
      if (active.value(QStringLiteral("sha256")).toString() == out.sha256) return out;
      for (const QJsonValue v : status.value(QStringLiteral("packs")).toArray()) {
        const QJsonObject verdict = v.toObject();
        if (earlier.contains(verdictKey(verdict)) ||
            verdict.value(QStringLiteral("file")).toString() != name ||
            verdict.value(QStringLiteral("verdict")).toString() != QLatin1String("refused"))
          continue;
        if (verdict.value(QStringLiteral("sha256")).toString() == out.sha256)
          throw DeviceError(Kind::Refused,
                            QStringLiteral("%1 refused the pack %2: %3")
                                .arg(client.profile().name, name,
                                     verdict.value(QStringLiteral("reason")).toString()));
        damaged = true;  // what arrived is not what was sent
      }
      if (waited.elapsed() > options.activationTimeoutSeconds * 1000)
        throw DeviceError(Kind::Refused,
                          QStringLiteral("%1 has not activated the pack %2 after %3 s (it is still "
                                         "uploaded there)")
                              .arg(client.profile().name, name)
                              .arg(options.activationTimeoutSeconds));
      throwIfCancelled(progress, QStringLiteral("the push of %1").arg(name));
      if (!damaged) QThread::msleep(100);
    }
    if (cycle >= options.retries)
      throw DeviceError(Kind::Verification,
                        QStringLiteral("the pack %1 arrived damaged on %2 %3 times")
                            .arg(name, client.profile().name)
                            .arg(cycle + 1));
  }
}

namespace {

// The start and the last registration of a session, from its log (a few hundred bytes).
void readSessionSummary(PortalClient& client, const LinkOptions& options, SessionEntry& entry) {
  int attempts = 0;
  QByteArray bytes;
  try {
    bytes = withRetries(options, attempts, [&] {
      return client.downloadBytes(sessionFolder(entry.name), QString::fromLatin1(kSessionLogName));
    });
  } catch (const DeviceError& e) {
    if (e.kind() == Kind::NotFound) return;  // a recording without Plumb's log
    throw;
  }
  const SessionLog log = parseSessionLog(bytes.toStdString(), entry.name.toStdString());
  for (const nlohmann::json& record : log.records) {
    const std::string type = record.value("type", "");
    if (type == "session") entry.started = QString::fromStdString(record.value("time", ""));
    if (type != "registration") continue;
    const std::string method = record.value("method", "");
    entry.registration =
        QString::fromStdString(method == "manual" ? method : record.value("status", ""));
    entry.room = QString::fromStdString(record.value("workspaceName", ""));
    entry.fitness = record.value("fitness", 0.0);
  }
}

}  // namespace

QVector<SessionEntry> listSessions(PortalClient& client, const LinkOptions& options) {
  int attempts = 0;
  QVector<SessionEntry> out;
  const auto sessions = withRetries(
      options, attempts, [&] { return client.list(QString::fromLatin1(kSessionsFolder)); });
  for (const PortalItem& item : sessions) {
    if (!item.folder) continue;
    SessionEntry entry;
    entry.name = item.name;
    const auto files =
        withRetries(options, attempts, [&] { return client.list(sessionFolder(item.name)); });
    for (const PortalItem& file : files) {
      if (file.folder) continue;
      ++entry.files;
      entry.bytes += file.size;
      if (file.name == QLatin1String(kSessionManifestName)) entry.complete = true;
    }
    if (entry.complete) readSessionSummary(client, options, entry);
    out.push_back(entry);
  }
  return out;
}

PullOutcome pullSession(PortalClient& client, const QString& session, const QString& folder,
                        const Progress& progress, const LinkOptions& options) {
  QDir target(folder);
  if (target.exists() && !target.isEmpty())
    throw DeviceError(
        Kind::Refused,
        QStringLiteral("%1 exists and is not empty; choose another folder").arg(folder));
  int attempts = 0;
  QByteArray manifestBytes;
  try {
    manifestBytes = withRetries(options, attempts, [&] {
      return client.downloadBytes(sessionFolder(session),
                                  QString::fromLatin1(kSessionManifestName));
    });
  } catch (const DeviceError& e) {
    if (e.kind() != Kind::NotFound) throw;
    throw DeviceError(Kind::NotFound,
                      QStringLiteral("%1 has no finished session %2 (no such session, or it is "
                                     "still being recorded)")
                          .arg(client.profile().name, session));
  }
  const SessionManifest manifest = parseSessionManifest(
      manifestBytes.toStdString(),
      QStringLiteral("%1 of %2").arg(kSessionManifestName, session).toStdString());

  // A folder of its own beside the target, made new (mkdtemp): nothing already there, a link
  // least of all, is followed, emptied or written into.
  QTemporaryDir fresh(QDir::cleanPath(QDir(folder).absolutePath()) +
                      QStringLiteral(".partial-XXXXXX"));
  if (!fresh.isValid())
    throw DeviceError(
        Kind::Refused,
        QStringLiteral("cannot make a folder beside %1: %2").arg(folder, fresh.errorString()));
  const QString partial = fresh.path();
  PullOutcome out;
  try {
    qint64 total = 0, done = 0;
    for (const SessionManifestFile& f : manifest.files) total += qint64(f.size);
    for (const SessionManifestFile& f : manifest.files) {
      const QString name = QString::fromStdString(f.name);
      const QString local = QDir(partial).filePath(name);
      QDir().mkpath(QFileInfo(local).absolutePath());
      QString remoteFolder = sessionFolder(session);
      const int slash = name.lastIndexOf(QLatin1Char('/'));
      if (slash >= 0)
        remoteFolder += QLatin1Char('\\') +
                        QString(name.left(slash)).replace(QLatin1Char('/'), QLatin1Char('\\'));
      const QString remoteName = name.mid(slash + 1);
      Progress fileProgress;
      fileProgress.cancel = progress.cancel;
      if (progress.report)
        fileProgress.report = [&](const std::string&, double fraction) {
          progress.report(
              "pulling " + session.toStdString(),
              total > 0 ? (double(done) + fraction * double(f.size)) / double(total) : 1.0);
        };
      const int before = attempts;
      withRetries(options, attempts, [&] {
        const qint64 size = client.download(remoteFolder, remoteName, local, fileProgress);
        if (quint64(size) != f.size || sha256OfFile(local.toStdString()) != f.sha256)
          throw DeviceError(
              Kind::Verification,
              QStringLiteral("%1 of session %2 does not match its manifest").arg(name, session));
      });
      out.retries += attempts - before - 1;
      done += qint64(f.size);
      ++out.files;
      out.bytes += qint64(f.size);
    }
    QFile manifestCopy(QDir(partial).filePath(QString::fromLatin1(kSessionManifestName)));
    if (!manifestCopy.open(QIODevice::WriteOnly) ||
        manifestCopy.write(manifestBytes) != manifestBytes.size())
      throw DeviceError(Kind::Refused,
                        QStringLiteral("cannot write %1").arg(manifestCopy.fileName()));
    manifestCopy.close();
    ++out.files;
    // The log's own checksums too: every record complete and intact.
    const QString logPath = QDir(partial).filePath(QString::fromLatin1(kSessionLogName));
    if (QFileInfo::exists(logPath)) {
      const SessionLog log = readSessionLog(logPath.toStdString());
      if (!log.lost.empty())
        throw DeviceError(Kind::Verification, QStringLiteral("the log of session %1 is damaged: %2")
                                                  .arg(session, QString::fromStdString(log.lost)));
    }
  } catch (...) {
    QDir(partial).removeRecursively();  // nothing half-pulled stays behind
    throw;
  }
  if (target.exists()) QDir().rmdir(folder);
  QFile::setPermissions(partial, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                     QFileDevice::ExeOwner | QFileDevice::ReadGroup |
                                     QFileDevice::ExeGroup | QFileDevice::ReadOther |
                                     QFileDevice::ExeOther);  // as mkdir makes folders, not 0700
  std::error_code ec;
  std::filesystem::rename(partial.toStdString(), QDir(folder).absolutePath().toStdString(), ec);
  if (ec)
    throw DeviceError(Kind::Refused, QStringLiteral("cannot move the session into %1: %2")
                                         .arg(folder, QString::fromStdString(ec.message())));
  out.folder = QDir(folder).absolutePath();
  progress.update("pulled " + session.toStdString(), 1.0);
  return out;
}

void deleteSession(PortalClient& client, const QString& session, const LinkOptions& options) {
  int attempts = 0;
  // Depth first: files, then the folders they were in, then the session folder.
  std::function<void(const QString&)> removeFolder = [&](const QString& remote) {
    const auto items = withRetries(options, attempts, [&] { return client.list(remote); });
    for (const PortalItem& item : items) {
      if (item.folder) removeFolder(remote + QLatin1Char('\\') + item.name);
      withRetries(options, attempts, [&] {
        try {
          client.remove(remote, item.name);
        } catch (const DeviceError& e) {
          if (e.kind() != Kind::NotFound) throw;  // gone already (a lost answer)
        }
      });
    }
  };
  removeFolder(sessionFolder(session));
  withRetries(options, attempts,
              [&] { client.remove(QString::fromLatin1(kSessionsFolder), session); });
}

namespace {

/// Uploads the scripted session `body` asks for and waits for it to be recorded.
QJsonObject recordScripted(PortalClient& client, const QJsonObject& body, double timeoutSeconds) {
  const QString request =
      QStringLiteral("session-%1.json")
          .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddHHmmsszzz")));
  client.uploadBytes(QString::fromLatin1(kRequestsFolder), request, QJsonDocument(body).toJson());
  QElapsedTimer waited;
  waited.start();
  while (waited.elapsed() < timeoutSeconds * 1000) {
    QThread::msleep(250);
    QJsonObject last = headsetStatus(client).value(QStringLiteral("lastSession")).toObject();
    if (last.value(QStringLiteral("request")).toString() != request) continue;
    if (!last.value(QStringLiteral("recorded")).toBool())
      throw DeviceError(Kind::Refused, QStringLiteral("the scripted session on %1 failed: %2")
                                           .arg(client.profile().name,
                                                last.value(QStringLiteral("error")).toString()));
    return last;
  }
  throw DeviceError(Kind::Unreachable, QStringLiteral("%1 did not record the session within %2 s")
                                           .arg(client.profile().name)
                                           .arg(timeoutSeconds));
}

}  // namespace

QJsonObject recordScriptedSession(PortalClient& client, int workspace, quint64 seed,
                                  double timeoutSeconds) {
  return recordScripted(client, {{"workspace", workspace}, {"seed", double(seed)}}, timeoutSeconds);
}

QJsonObject recordScriptedWalk(PortalClient& client, double lengthM, quint64 seed,
                               double timeoutSeconds) {
  return recordScripted(client, {{"walk", true}, {"walkLength", lengthM}, {"seed", double(seed)}},
                        timeoutSeconds);
}

}  // namespace plumb::device
