#pragma once
// A Windows Device Portal client for the App File Explorer API of a HoloLens 2 (and of
// plumb-headset, which serves the same interface). Calls are synchronous: each runs its own
// event loop, so the command line and a GUI worker thread can both use them.
//
// - Basic authentication on every request.
// - TLS: the device's self-signed certificate is trusted on first use (through `trust`) and
//   pinned by its SHA-256 fingerprint after that; another certificate is refused before any
//   credentials are sent.
// - CSRF: non-GET requests carry X-CSRF-Token, equal to the CSRF-Token cookie the device set on
//   a GET; a 403 refreshes the token once.
// - Uploads use a multipart body with an unquoted boundary and extract=false, as the device
//   needs. Downloads go to a temporary file that is renamed into place once complete.
// - Progress is reported and cancellation honoured; a cut connection raises
//   DeviceError(Unreachable), which callers may retry.

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QVector>
#include <functional>
#include <memory>

#include "device/DeviceProfiles.h"
#include "headset/common/Progress.h"

class QIODevice;

namespace plumb::device {

/// Asked once for a device whose certificate is not pinned yet; true trusts it.
using TrustPrompt = std::function<bool(const QString& deviceName, const QString& fingerprint)>;

struct PortalItem {
  QString name;
  qint64 size = 0;
  bool folder = false;
};

class PortalClient {
 public:
  PortalClient(DeviceProfile profile, QString password, TrustPrompt trust);
  ~PortalClient();
  PortalClient(const PortalClient&) = delete;
  PortalClient& operator=(const PortalClient&) = delete;

  /// The profile, with the fingerprint filled in once the certificate has been trusted.
  const DeviceProfile& profile() const;

  /// The Plumb app's PackageFullName (from the packages listing; cached).
  QString packageFullName();

  /// The entries of a LocalState folder ("\LocalState\sessions").
  QVector<PortalItem> list(const QString& folder);
  /// A file's bytes (small files: status, manifests).
  QByteArray downloadBytes(const QString& folder, const QString& name);
  /// A file into `localPath` (through `localPath`.part); returns its size.
  qint64 download(const QString& folder, const QString& name, const QString& localPath,
                  const Progress& progress);
  void upload(const QString& folder, const QString& remoteName, const QString& localPath,
              const Progress& progress);
  void uploadBytes(const QString& folder, const QString& remoteName, const QByteArray& bytes);
  void remove(const QString& folder, const QString& name);
  void rename(const QString& folder, const QString& name, const QString& newName);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plumb::device
