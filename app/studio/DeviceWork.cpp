#include "studio/DeviceWork.h"

#include <QDir>
#include <QFileInfo>

#include "device/DeviceError.h"
#include "studio/DevicesPanel.h"
#include "studio/Dialogs.h"
#include "studio/TaskRunner.h"
#include "studio/document/SiteDocument.h"

namespace plumb::studio {

DeviceWork::DeviceWork(const StudioParts& parts) : QObject(parts.window), parts_(parts) {
  DevicesPanel* devices = parts_.devices;
  connect(devices, &DevicesPanel::addRequested, this, &DeviceWork::addDevice);
  connect(devices, &DevicesPanel::refreshRequested, this, &DeviceWork::refreshSessions);
  connect(devices, &DevicesPanel::pushRequested, this, &DeviceWork::pushToDevice);
  connect(devices, &DevicesPanel::deleteRequested, this, &DeviceWork::deleteFromDevice);
  connect(devices, &DevicesPanel::pullRequested, this, [this](const QString& session) {
    const QString folder =
        parts_.dialogs->existingFolder(parts_.window, tr("Pull the session into"));
    if (!folder.isEmpty()) pullFromDevice(session, folder);
  });
  showDevices();
}

void DeviceWork::showDevices() {
  try {
    parts_.devices->setDevices(device::loadProfiles(), parts_.devices->currentDevice());
  } catch (const device::DeviceError& e) {
    parts_.devices->setState(e.message());
  }
}

std::optional<std::pair<device::DeviceProfile, QString>> DeviceWork::deviceAndPassword() {
  const QString name = parts_.devices->currentDevice();
  std::optional<device::DeviceProfile> profile;
  try {
    profile = device::findProfile(name);
  } catch (const device::DeviceError& e) {
    parts_.dialogs->error(parts_.window, tr("Devices"), e.message());
    return std::nullopt;
  }
  if (!profile) return std::nullopt;
  QString password = parts_.document->devicePassword(name);
  if (password.isEmpty()) password = parts_.dialogs->password(parts_.window, name);
  if (password.isEmpty()) return std::nullopt;
  return std::make_pair(*profile, password);
}

device::TrustPrompt DeviceWork::trustPrompt() {
  // Asked on the worker thread, answered on the GUI thread (which waits on nothing meanwhile).
  return [this](const QString& name, const QString& fingerprint) {
    bool answer = false;
    QMetaObject::invokeMethod(
        this, [&] { answer = parts_.dialogs->trustCertificate(parts_.window, name, fingerprint); },
        Qt::BlockingQueuedConnection);
    return answer;
  };
}

void DeviceWork::runOnDevice(
    const QString& what, const std::function<void(device::PortalClient&, const Progress&)>& work,
    const std::function<void()>& done) {
  const auto chosen = deviceAndPassword();
  if (!chosen) return;
  const auto [profile, password] = *chosen;
  const device::TrustPrompt trust = trustPrompt();
  parts_.tasks->run(
      what,
      [profile = profile, password = password, trust, work](const Progress& progress) {
        device::PortalClient client(profile, password, trust);
        work(client, progress);
        if (client.profile().fingerprint != profile.fingerprint)
          device::saveProfile(client.profile());  // trusted just now: pinned from here on
      },
      [this, name = profile.name, password = password, done] {
        parts_.document->setDevicePassword(name, password);
        done();
      });
}

void DeviceWork::addDevice() {
  const std::optional<Dialogs::NewDevice> entry = parts_.dialogs->newDevice(parts_.window);
  if (!entry) return;
  const QString password = parts_.dialogs->password(parts_.window, entry->name);
  if (password.isEmpty()) return;
  const device::DeviceProfile profile{entry->name, entry->url, entry->user, {}};
  const device::TrustPrompt trust = trustPrompt();
  auto package = std::make_shared<QString>();
  parts_.tasks->run(
      tr("Connecting to %1").arg(profile.name),
      [profile, password, trust, package](const Progress&) {
        device::PortalClient client(profile, password, trust);
        *package = client.packageFullName();  // checks the address, the credentials, the app
        device::saveProfile(client.profile());
      },
      [this, profile, password, package] {
        parts_.document->setDevicePassword(profile.name, password);
        parts_.devices->setDevices(device::loadProfiles(), profile.name);
        parts_.devices->setState(tr("%1 added: the Plumb app is %2.").arg(profile.name, *package));
        emit devicesChanged();
      });
}

void DeviceWork::refreshSessions() {
  auto sessions = std::make_shared<QVector<device::SessionEntry>>();
  const QString name = parts_.devices->currentDevice();
  runOnDevice(
      tr("Listing the sessions on %1").arg(name),
      [sessions](device::PortalClient& client, const Progress&) {
        *sessions = device::listSessions(client);
      },
      [this, sessions, name] {
        parts_.devices->setSessions(*sessions);
        parts_.devices->setState(
            tr("Connected to %1: %2 sessions.").arg(name).arg(sessions->size()));
      });
}

void DeviceWork::pushToDevice() {
  if (parts_.document->packPath().isEmpty()) return;
  auto outcome = std::make_shared<device::PushOutcome>();
  const QString pack = parts_.document->packPath(), name = parts_.devices->currentDevice();
  runOnDevice(
      tr("Pushing %1 to %2").arg(QFileInfo(pack).fileName(), name),
      [outcome, pack](device::PortalClient& client, const Progress& progress) {
        *outcome = device::pushPack(client, pack, progress);
      },
      [this, outcome, pack, name] {
        parts_.devices->setState(
            tr("%1 is active on %2 (SHA-256 %3).")
                .arg(QFileInfo(pack).fileName(), name, outcome->sha256.left(16)));
      });
}

void DeviceWork::pullFromDevice(const QString& session, const QString& intoFolder) {
  const QString folder = QDir(intoFolder).filePath(session);
  auto outcome = std::make_shared<device::PullOutcome>();
  runOnDevice(
      tr("Pulling %1").arg(session),
      [outcome, session, folder](device::PortalClient& client, const Progress& progress) {
        *outcome = device::pullSession(client, session, folder, progress);
      },
      [this, outcome, session] {
        parts_.devices->setState(tr("%1 pulled into %2: %3 files, verified.")
                                     .arg(session, outcome->folder)
                                     .arg(outcome->files));
      });
}

void DeviceWork::deleteFromDevice(const QString& session) {
  if (!parts_.dialogs->confirm(parts_.window, tr("Delete a session"),
                               tr("Delete %1 from %2? This cannot be undone.")
                                   .arg(session, parts_.devices->currentDevice())))
    return;
  runOnDevice(
      tr("Deleting %1").arg(session),
      [session](device::PortalClient& client, const Progress&) {
        device::deleteSession(client, session);
      },
      [this] {
        QMetaObject::invokeMethod(this, &DeviceWork::refreshSessions, Qt::QueuedConnection);
      });
}

}  // namespace plumb::studio
