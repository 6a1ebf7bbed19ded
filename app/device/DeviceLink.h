#pragma once
// What the desktop does with a headset, on top of PortalClient: push a pack and see it
// activated, list, pull, verify and delete recorded sessions, and (on the emulator) ask for a
// scripted session. The command line and Plumb Studio call these same functions.

#include <QJsonObject>
#include <QString>
#include <QVector>

#include "device/PortalClient.h"

namespace plumb::device {

constexpr const char* kPacksFolder = "\\LocalState\\packs";
constexpr const char* kSessionsFolder = "\\LocalState\\sessions";
constexpr const char* kRequestsFolder = "\\LocalState\\requests";
constexpr const char* kStateFolder = "\\LocalState";

struct LinkOptions {
  int retries = 4;                 ///< Further attempts after a cut connection.
  double retryDelaySeconds = 0.5;  ///< Doubles after each failed attempt.
  double activationTimeoutSeconds = 120;
};

/// The app's status.json.
QJsonObject headsetStatus(PortalClient& client, const LinkOptions& options = {});

struct PushOutcome {
  QString sha256;         ///< Of the pack file, as the headset activated it.
  QString contentSha256;  ///< The pack's own content hash.
  qint64 bytes = 0;
  int attempts = 0;
};

/// Verifies the pack locally, uploads it (as NAME.uploading, then renamed, so the app never
/// sees a partial file), retries a cut transfer, and returns once the headset reports this exact
/// pack (SHA-256) active. Throws DeviceError when the headset refuses it or the link fails for
/// good, and plumb::Error when the local pack is damaged.
PushOutcome pushPack(PortalClient& client, const QString& packPath, const Progress& progress,
                     const LinkOptions& options = {});

struct SessionEntry {
  QString name;
  int files = 0;
  qint64 bytes = 0;
  bool complete = false;  ///< Its manifest is there (the recording is finished).
  /// From the session's log (finished sessions): when it started, and its last registration.
  QString started;
  QString room;
  QString registration;  ///< "registered", "ambiguous", "failed", or "manual"; empty: none.
  double fitness = 0;
};

QVector<SessionEntry> listSessions(PortalClient& client, const LinkOptions& options = {});

struct PullOutcome {
  QString folder;
  int files = 0;
  qint64 bytes = 0;
  int retries = 0;
};

/// Downloads every file of a session into `folder` (which must not exist, or be empty),
/// through `folder`.partial, checks each against the session's manifest (size and SHA-256) and
/// the log's checksums, and only then renames it into place.
PullOutcome pullSession(PortalClient& client, const QString& session, const QString& folder,
                        const Progress& progress, const LinkOptions& options = {});

/// Deletes a session's files, then its folder.
void deleteSession(PortalClient& client, const QString& session, const LinkOptions& options = {});

/// Emulator only: asks for a scripted session in `workspace` and waits for it to be recorded.
/// Returns the status's lastSession record; throws DeviceError when it failed.
QJsonObject recordScriptedSession(PortalClient& client, int workspace, quint64 seed,
                                  double timeoutSeconds = 600);
/// The same for a walk of at least `lengthM` through the scene's rooms, registered as it is
/// walked: lastSession's "walk" gives its registrations, those accepted and the rooms.
QJsonObject recordScriptedWalk(PortalClient& client, double lengthM, quint64 seed,
                               double timeoutSeconds = 900);

}  // namespace plumb::device
