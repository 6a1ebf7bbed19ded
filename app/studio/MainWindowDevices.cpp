// The main window's side of the device link: the Devices dock's actions, each a background
// task on a Device Portal client (app/device), the same functions as plumb device/push/pull.

#include <QDir>
#include <QFileInfo>

#include "device/DeviceError.h"
#include "studio/DevicesPanel.h"
#include "studio/Dialogs.h"
#include "studio/MainWindow.h"
#include "studio/document/SiteDocument.h"

namespace plumb::studio {

void MainWindow::showDevices() {
  try {
    devices_->setDevices(device::loadProfiles(), devices_->currentDevice());
  } catch (const device::DeviceError& e) {
    devices_->setState(e.message());
  }
}

std::optional<std::pair<device::DeviceProfile, QString>> MainWindow::deviceAndPassword() {
  const QString name = devices_->currentDevice();
  std::optional<device::DeviceProfile> profile;
  try {
    profile = device::findProfile(name);
  } catch (const device::DeviceError& e) {
    dialogs_->error(this, tr("Devices"), e.message());
    return std::nullopt;
  }
  if (!profile) return std::nullopt;
  QString password = document_->devicePassword(name);
  if (password.isEmpty()) password = dialogs_->password(this, name);
  if (password.isEmpty()) return std::nullopt;
  return std::make_pair(*profile, password);
}

device::TrustPrompt MainWindow::trustPrompt() {
  // Asked on the worker thread, answered on the GUI thread (which waits on nothing meanwhile).
  return [this](const QString& name, const QString& fingerprint) {
    bool answer = false;
    QMetaObject::invokeMethod(
        this, [&] { answer = dialogs_->trustCertificate(this, name, fingerprint); },
        Qt::BlockingQueuedConnection);
    return answer;
  };
}

void MainWindow::runOnDevice(const QString& what,
                             std::function<void(device::PortalClient&, const Progress&)> work,
                             std::function<void()> done) {
  const auto chosen = deviceAndPassword();
  if (!chosen) return;
  const auto [profile, password] = *chosen;
  const device::TrustPrompt trust = trustPrompt();
  runTask(
      what,
      [profile = profile, password = password, trust, work](const Progress& progress) {
        device::PortalClient client(profile, password, trust);
        work(client, progress);
        if (client.profile().fingerprint != profile.fingerprint)
          device::saveProfile(client.profile());  // trusted just now: pinned from here on
      },
      [this, name = profile.name, password = password, done] {
        document_->setDevicePassword(name, password);
        done();
      });
}

void MainWindow::addDevice() {
  const std::optional<Dialogs::NewDevice> entry = dialogs_->newDevice(this);
  if (!entry) return;
  const QString password = dialogs_->password(this, entry->name);
  if (password.isEmpty()) return;
  const device::DeviceProfile profile{entry->name, entry->url, entry->user, {}};
  const device::TrustPrompt trust = trustPrompt();
  auto package = std::make_shared<QString>();
  runTask(
      tr("Connecting to %1").arg(profile.name),
      [profile, password, trust, package](const Progress&) {
        device::PortalClient client(profile, password, trust);
        *package = client.packageFullName();  // checks the address, the credentials, the app
        device::saveProfile(client.profile());
      },
      [this, profile, password, package] {
        document_->setDevicePassword(profile.name, password);
        devices_->setDevices(device::loadProfiles(), profile.name);
        devices_->setState(tr("%1 added: the Plumb app is %2.").arg(profile.name, *package));
        updateActions();
      });
}

void MainWindow::refreshSessions() {
  auto sessions = std::make_shared<QVector<device::SessionEntry>>();
  const QString name = devices_->currentDevice();
  runOnDevice(
      tr("Listing the sessions on %1").arg(name),
      [sessions](device::PortalClient& client, const Progress&) {
        *sessions = device::listSessions(client);
      },
      [this, sessions, name] {
        devices_->setSessions(*sessions);
        devices_->setState(tr("Connected to %1: %2 sessions.").arg(name).arg(sessions->size()));
      });
}

void MainWindow::pushToDevice() {
  if (document_->packPath().isEmpty()) return;
  auto outcome = std::make_shared<device::PushOutcome>();
  const QString pack = document_->packPath(), name = devices_->currentDevice();
  runOnDevice(
      tr("Pushing %1 to %2").arg(QFileInfo(pack).fileName(), name),
      [outcome, pack](device::PortalClient& client, const Progress& progress) {
        *outcome = device::pushPack(client, pack, progress);
      },
      [this, outcome, pack, name] {
        devices_->setState(tr("%1 is active on %2 (SHA-256 %3).")
                               .arg(QFileInfo(pack).fileName(), name, outcome->sha256.left(16)));
      });
}

void MainWindow::pullFromDevice(const QString& session, const QString& intoFolder) {
  const QString folder = QDir(intoFolder).filePath(session);
  auto outcome = std::make_shared<device::PullOutcome>();
  runOnDevice(
      tr("Pulling %1").arg(session),
      [outcome, session, folder](device::PortalClient& client, const Progress& progress) {
        *outcome = device::pullSession(client, session, folder, progress);
      },
      [this, outcome, session] {
        devices_->setState(tr("%1 pulled into %2: %3 files, verified.")
                               .arg(session, outcome->folder)
                               .arg(outcome->files));
      });
}

void MainWindow::deleteFromDevice(const QString& session) {
  if (!dialogs_->confirm(
          this, tr("Delete a session"),
          tr("Delete %1 from %2? This cannot be undone.").arg(session, devices_->currentDevice())))
    return;
  runOnDevice(
      tr("Deleting %1").arg(session),
      [session](device::PortalClient& client, const Progress&) {
        device::deleteSession(client, session);
      },
      [this] {
        QMetaObject::invokeMethod(this, &MainWindow::refreshSessions, Qt::QueuedConnection);
      });
}

}  // namespace plumb::studio
