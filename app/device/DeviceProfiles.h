#pragma once
// The headsets the user works with: a name, the Device Portal address, the user, and the
// certificate's fingerprint once trusted. Passwords are never stored (they are asked for, or
// come from PLUMB_DEVICE_PASSWORD).
//
// Kept in <config>/devices.json: $PLUMB_CONFIG_DIR when set, else Qt's per-user config folder
// (~/.config/plumb).

#include <QString>
#include <QVector>
#include <optional>

namespace plumb::device {

struct DeviceProfile {
  QString name;
  QString url;  ///< "https://192.168.1.40" or "http://127.0.0.1:10080"
  QString user;
  QString fingerprint;  ///< SHA-256 of the certificate, "AB:CD:..."; empty until trusted.
};

QString profilesPath();

/// Throws DeviceError(Refused) naming the file when it is unreadable.
QVector<DeviceProfile> loadProfiles();
std::optional<DeviceProfile> findProfile(const QString& name);
/// Adds or replaces the profile of the same name; written atomically.
void saveProfile(const DeviceProfile& profile);
/// False when there was no such profile.
bool removeProfile(const QString& name);

}  // namespace plumb::device
