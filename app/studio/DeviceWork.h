#pragma once
// Plumb Studio's side of the device link: the Devices dock's actions, each a background task
// on a Device Portal client (app/device), the same functions as plumb device, push and pull.
// A headset's password is asked once per run and kept in memory only (SiteDocument).

#include <QObject>
#include <functional>
#include <optional>
#include <utility>

#include "device/DeviceLink.h"
#include "studio/StudioParts.h"

namespace plumb::studio {

class DeviceWork : public QObject {
  Q_OBJECT
 public:
  /// Connects the Devices dock's requests and lists the known headsets.
  explicit DeviceWork(const StudioParts& parts);

  /// Adds a headset: asks its details and password, checks them, asks to trust its certificate.
  void addDevice();
  void refreshSessions();
  /// Pushes the pack open (the document's) to the chosen headset and makes it active there.
  void pushToDevice();
  /// Pulls `session` into `intoFolder`/SESSION, verified.
  void pullFromDevice(const QString& session, const QString& intoFolder);
  /// Deletes `session` from the headset, once confirmed.
  void deleteFromDevice(const QString& session);
  /// Lists the known headsets in the dock.
  void showDevices();

 signals:
  /// The headsets known changed (the window's actions depend on them).
  void devicesChanged();

 private:
  /// The chosen device and its password (asked once per run); nothing when cancelled.
  std::optional<std::pair<device::DeviceProfile, QString>> deviceAndPassword();
  /// Runs `work` with a client of the chosen device on the worker thread.
  void runOnDevice(const QString& what,
                   const std::function<void(device::PortalClient&, const Progress&)>& work,
                   const std::function<void()>& done);
  /// The trust-on-first-use question, for a client on a worker thread.
  device::TrustPrompt trustPrompt();

  StudioParts parts_;
};

}  // namespace plumb::studio
