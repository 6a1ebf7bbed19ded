#include "device/DeviceProfiles.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include "device/DeviceError.h"
#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"

namespace plumb::device {
namespace {

void writeProfiles(const QVector<DeviceProfile>& profiles) {
  QJsonArray list;
  for (const DeviceProfile& p : profiles)
    list.append(QJsonObject{
        {"name", p.name}, {"url", p.url}, {"user", p.user}, {"certificateSha256", p.fingerprint}});
  const QString path = profilesPath();
  QDir().mkpath(QFileInfo(path).absolutePath());
  try {
    writeFileAtomically(path.toStdString(),
                        QJsonDocument(QJsonObject{{"devices", list}}).toJson().toStdString());
  } catch (const Error& e) {
    throw DeviceError(DeviceError::Kind::Refused,
                      QStringLiteral("cannot save the device list %1: %2")
                          .arg(path, QString::fromStdString(e.detail())));
  }
}

}  // namespace

QString profilesPath() {
  QString folder = qEnvironmentVariable("PLUMB_CONFIG_DIR");
  if (folder.isEmpty())
    folder = QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation) +
             QStringLiteral("/plumb");
  return QDir(folder).filePath(QStringLiteral("devices.json"));
}

QVector<DeviceProfile> loadProfiles() {
  QFile file(profilesPath());
  if (!file.exists()) return {};
  if (!file.open(QIODevice::ReadOnly))
    throw DeviceError(DeviceError::Kind::Refused,
                      QStringLiteral("cannot read the device list %1").arg(file.fileName()));
  QJsonParseError error{};
  const QJsonDocument document = QJsonDocument::fromJson(file.readAll(), &error);
  if (error.error != QJsonParseError::NoError || !document.isObject())
    throw DeviceError(DeviceError::Kind::Refused,
                      QStringLiteral("the device list %1 is damaged (%2); fix or remove it")
                          .arg(file.fileName(), error.errorString()));
  QVector<DeviceProfile> out;
  for (const QJsonValue& v : document.object().value(QStringLiteral("devices")).toArray()) {
    const QJsonObject o = v.toObject();
    out.push_back({o.value(QStringLiteral("name")).toString(),
                   o.value(QStringLiteral("url")).toString(),
                   o.value(QStringLiteral("user")).toString(),
                   o.value(QStringLiteral("certificateSha256")).toString()});
  }
  return out;
}

std::optional<DeviceProfile> findProfile(const QString& name) {
  for (const DeviceProfile& p : loadProfiles())
    if (p.name == name) return p;
  return std::nullopt;
}

void saveProfile(const DeviceProfile& profile) {
  QVector<DeviceProfile> profiles = loadProfiles();
  bool replaced = false;
  for (DeviceProfile& p : profiles) {
    if (p.name == profile.name) {
      p = profile;
      replaced = true;
    }
  }
  if (!replaced) profiles.push_back(profile);
  writeProfiles(profiles);
}

bool removeProfile(const QString& name) {
  QVector<DeviceProfile> profiles = loadProfiles();
  const int before = profiles.size();
  profiles.erase(std::remove_if(profiles.begin(), profiles.end(),
                                [&](const DeviceProfile& p) { return p.name == name; }),
                 profiles.end());
  if (profiles.size() == before) return false;
  writeProfiles(profiles);
  return true;
}

}  // namespace plumb::device
