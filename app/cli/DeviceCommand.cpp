// `plumb device`, `push`, `sessions`, `pull` and `record`: the desktop's side of the link to a
// headset (or to plumb-headset, which serves the same Device Portal).

#include <termios.h>
#include <unistd.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>
#include <QUrl>
#include <cstdio>
#include <memory>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "device/DeviceError.h"
#include "device/DeviceLink.h"

namespace plumb::cli {
namespace {

using device::DeviceError;
using device::DeviceProfile;
using device::PortalClient;

const PositionalSpec kName{"NAME", "The device's name."};

// A line typed at the terminal (not echoed when `secret`); empty when there is no terminal.
QString askTerminal(const QString& question, bool secret) {
  std::FILE* tty = std::fopen("/dev/tty", "r+");
  if (!tty) return {};
  std::fprintf(tty, "%s", qPrintable(question));
  std::fflush(tty);
  termios saved{};
  const bool hide = secret && tcgetattr(fileno(tty), &saved) == 0;
  if (hide) {
    termios quiet = saved;
    quiet.c_lflag &= ~tcflag_t(ECHO);
    tcsetattr(fileno(tty), TCSANOW, &quiet);
  }
  char line[512] = {0};
  const bool got = std::fgets(line, sizeof line, tty) != nullptr;
  if (hide) {
    tcsetattr(fileno(tty), TCSANOW, &saved);
    std::fprintf(tty, "\n");
  }
  std::fclose(tty);
  return got ? QString::fromLocal8Bit(line).trimmed() : QString();
}

QString devicePassword(const DeviceProfile& profile) {
  if (qEnvironmentVariableIsSet("PLUMB_DEVICE_PASSWORD"))
    return qEnvironmentVariable("PLUMB_DEVICE_PASSWORD");
  QString typed =
      askTerminal(QStringLiteral("Password for %1 on %2: ").arg(profile.user, profile.name), true);
  if (typed.isEmpty())
    throw DeviceError(DeviceError::Kind::Unauthorized,
                      QStringLiteral("no password for %1: type it, or set PLUMB_DEVICE_PASSWORD")
                          .arg(profile.name));
  return typed;
}

device::TrustPrompt trustPrompt(bool trustOnFirstUse) {
  return [trustOnFirstUse](const QString& name, const QString& fingerprint) {
    if (trustOnFirstUse) return true;
    const QString answer = askTerminal(
        QStringLiteral("%1 presents a certificate with SHA-256\n  %2\nCompare it with the one the "
                       "headset shows. Trust it? [y/N] ")
            .arg(name, fingerprint),
        false);
    return answer.compare(QLatin1String("y"), Qt::CaseInsensitive) == 0 ||
           answer.compare(QLatin1String("yes"), Qt::CaseInsensitive) == 0;
  };
}

// A client for a saved device; `save` afterwards keeps a certificate trusted meanwhile.
struct Connection {
  DeviceProfile saved;
  std::unique_ptr<PortalClient> client;
  void save() const {
    if (client->profile().fingerprint != saved.fingerprint) device::saveProfile(client->profile());
  }
};

Connection connect(const QString& name, bool trustOnFirstUse = false) {
  const std::optional<DeviceProfile> profile = device::findProfile(name);
  if (!profile)
    throw DeviceError(DeviceError::Kind::NotFound,
                      QStringLiteral("no device named '%1' (see plumb device list; add one with "
                                     "plumb device add)")
                          .arg(name));
  Connection c{*profile, std::make_unique<PortalClient>(*profile, devicePassword(*profile),
                                                        trustPrompt(trustOnFirstUse))};
  return c;
}

QString megabytes(qint64 bytes) {
  return QString::number(double(bytes) / 1e6, 'f', 1) + " MB";
}

void checkUrl(const QUrl& url) {
  const bool loopback =
      url.host() == QLatin1String("127.0.0.1") || url.host() == QLatin1String("localhost");
  if (!url.isValid() ||
      (url.scheme() != QLatin1String("https") && url.scheme() != QLatin1String("http")))
    throw UsageError("--url wants https://ADDRESS[:PORT]");
  if (url.scheme() == QLatin1String("http") && !loopback)
    throw UsageError(
        "plain HTTP only reaches a headset over USB (127.0.0.1); use https:// on a network");
}

int runDeviceAdd(const Arguments& args) {
  DeviceProfile profile{args.positional(0), args.text("url"), args.text("user"), {}};
  checkUrl(QUrl(profile.url));
  // Connect once: checks the address and the credentials, and trusts the certificate.
  PortalClient client(profile, devicePassword(profile),
                      trustPrompt(args.isSet("trust-on-first-use")));
  const QString package = client.packageFullName();
  device::saveProfile(client.profile());
  printLine(
      QStringLiteral("Added %1 (%2): the Plumb app is %3").arg(profile.name, profile.url, package));
  if (!client.profile().fingerprint.isEmpty())
    printLine(QStringLiteral("Certificate SHA-256 %1 (pinned)").arg(client.profile().fingerprint));
  return kExitOk;
}

int runDeviceRemove(const Arguments& args) {
  const QString& name = args.positional(0);
  if (!device::removeProfile(name))
    throw DeviceError(DeviceError::Kind::NotFound,
                      QStringLiteral("no device named '%1'").arg(name));
  printLine(QStringLiteral("Removed %1").arg(name));
  return kExitOk;
}

int runDeviceList(const Arguments& args) {
  QJsonArray list;
  for (const DeviceProfile& p : device::loadProfiles()) {
    list.append(QJsonObject{
        {"name", p.name}, {"url", p.url}, {"user", p.user}, {"certificateSha256", p.fingerprint}});
    if (!args.isSet("json"))
      printLine(QStringLiteral("%1  %2  user %3  %4")
                    .arg(p.name, p.url, p.user,
                         p.fingerprint.isEmpty()
                             ? QStringLiteral("(certificate not trusted yet)")
                             : QStringLiteral("certificate ") + p.fingerprint.left(23) + "..."));
  }
  if (args.isSet("json")) printJson(QJsonObject{{"devices", list}});
  return kExitOk;
}

int runPush(const Arguments& args) {
  const QString name = args.text("device");
  Connection c = connect(name);
  const device::PushOutcome out =
      device::pushPack(*c.client, args.positional(0), consoleProgress(args.isSet("quiet")));
  c.save();
  const QJsonObject summary{{"device", name},
                            {"pack", args.positional(0)},
                            {"sha256", out.sha256},
                            {"contentSha256", out.contentSha256},
                            {"bytes", double(out.bytes)},
                            {"attempts", out.attempts},
                            {"active", true}};
  return printOutcome(args, summary, [&] {
    printLine(QStringLiteral("%1 is active on %2 (SHA-256 %3, %4, %5 attempt(s))")
                  .arg(args.positional(0), name, out.sha256.left(16), megabytes(out.bytes))
                  .arg(out.attempts));
  });
}

int runSessions(const Arguments& args) {
  const QString name = args.text("device");
  Connection c = connect(name);
  if (args.isSet("delete")) {
    device::deleteSession(*c.client, args.text("delete"));
    c.save();
    printLine(QStringLiteral("Deleted session %1 from %2").arg(args.text("delete"), name));
    return kExitOk;
  }
  const QVector<device::SessionEntry> sessions = device::listSessions(*c.client);
  c.save();
  QJsonArray list;
  for (const device::SessionEntry& s : sessions) {
    list.append(QJsonObject{{"name", s.name},
                            {"files", s.files},
                            {"bytes", double(s.bytes)},
                            {"complete", s.complete},
                            {"started", s.started},
                            {"room", s.room},
                            {"registration", s.registration},
                            {"fitness", s.fitness}});
    if (!args.isSet("json"))
      printLine(QStringLiteral("%1  %2 files  %3%4%5")
                    .arg(s.name)
                    .arg(s.files)
                    .arg(megabytes(s.bytes),
                         s.complete ? QString() : QStringLiteral("  (recording)"),
                         s.registration.isEmpty() ? QString()
                                                  : QStringLiteral("  %1 in %2 (fitness %3)")
                                                        .arg(s.registration, s.room)
                                                        .arg(s.fitness, 0, 'f', 3)));
  }
  return printOutcome(args, {{"device", name}, {"sessions", list}}, [&] {
    if (sessions.isEmpty()) printLine(QStringLiteral("No sessions on %1").arg(name));
  });
}

int runPull(const Arguments& args) {
  const QString name = args.text("device");
  const QString& session = args.positional(0);
  Connection c = connect(name);
  const device::PullOutcome out = device::pullSession(*c.client, session, args.text("output"),
                                                      consoleProgress(args.isSet("quiet")));
  if (args.isSet("delete-after")) device::deleteSession(*c.client, session);
  c.save();
  const QJsonObject summary{{"device", name},
                            {"session", session},
                            {"folder", out.folder},
                            {"files", out.files},
                            {"bytes", double(out.bytes)},
                            {"retries", out.retries},
                            {"verified", true},
                            {"deletedFromDevice", args.isSet("delete-after")}};
  return printOutcome(args, summary, [&] {
    printLine(QStringLiteral("Pulled %1 into %2: %3 files, %4, verified")
                  .arg(session, out.folder)
                  .arg(out.files)
                  .arg(megabytes(out.bytes)));
  });
}

int runRecord(const Arguments& args) {
  Connection c = connect(args.text("device"));
  const bool walk = args.isSet("walk");
  const QJsonObject session =
      walk
          ? device::recordScriptedWalk(*c.client, args.number("walk-length"), args.count("seed"))
          : device::recordScriptedSession(*c.client, args.integer("workspace"), args.count("seed"));
  c.save();
  return printOutcome(args, session, [&] {
    if (walk) {
      const QJsonObject w = session.value(QStringLiteral("walk")).toObject();
      printLine(QStringLiteral("Recorded walk %1 (%2 registrations, %3 accepted, %4 rooms)")
                    .arg(session.value(QStringLiteral("name")).toString())
                    .arg(w.value(QStringLiteral("registrations")).toInt())
                    .arg(w.value(QStringLiteral("accepted")).toInt())
                    .arg(w.value(QStringLiteral("rooms")).toInt()));
      return;
    }
    printLine(QStringLiteral("Recorded session %1 (registration %2, workspace %3)")
                  .arg(session.value(QStringLiteral("name")).toString(),
                       session.value(QStringLiteral("registration")).toString())
                  .arg(session.value(QStringLiteral("workspace")).toInt()));
  });
}

}  // namespace

Command deviceAddCommand() {
  CommandSpec spec{
      "device add",
      "Add a headset Plumb talks to (Windows Device Portal), trusting its certificate.",
      {kName},
      {text({"url"}, "URL",
            "Device Portal address (https://IP, or http://127.0.0.1:10080 over USB).")
           .require(),
       text({"user"}, "U", "Device Portal user.").require(),
       flag({"trust-on-first-use"},
            "Trust the certificate the device presents now without asking (for scripts)."),
       jsonFlag()}};
  return {spec, runDeviceAdd};
}

Command deviceListCommand() {
  return {{"device list", "The headsets Plumb talks to.", {}, {jsonFlag()}}, runDeviceList};
}

Command deviceRemoveCommand() {
  return {{"device remove", "Forget a headset.", {kName}, {jsonFlag()}}, runDeviceRemove};
}

Command pushCommand() {
  CommandSpec spec{"push",
                   "Push a pack to a headset and wait until it is active.",
                   {{"PACK", "The pack to push."}},
                   {deviceOption(), jsonFlag(), quietFlag()}};
  return {spec, runPush};
}

Command sessionsCommand() {
  CommandSpec spec{"sessions",
                   "The sessions recorded on a headset.",
                   {},
                   {deviceOption(), jsonFlag(),
                    text({"delete"}, "SESSION", "Delete this session from the headset.")}};
  return {spec, runSessions};
}

Command pullCommand() {
  CommandSpec spec{"pull",
                   "Copy a recorded session from a headset and verify it.",
                   {{"SESSION", "The session to pull."}},
                   {deviceOption(), outputOption("DIR", "Folder to write the session into."),
                    flag({"delete-after"}, "Delete it from the headset once verified."), jsonFlag(),
                    quietFlag()}};
  return {spec, runPull};
}

Command recordCommand() {
  CommandSpec spec{
      "record",
      "Emulator only: run a scripted session on plumb-headset (walk into a room of "
      "its as-built scene, capture, register, record).",
      {},
      {deviceOption(), integer({"workspace"}, "N", "Room of the pack to stand in.", "0"),
       integer({"seed"}, "S", "Simulation seed.", "1"),
       flag({"walk"},
            "A walk through the scene's rooms instead, registered frame by frame as it is "
            "walked (the live pose in the headset's status)."),
       number({"walk-length"}, "METRES", "The walk's least length.", "20"), jsonFlag()}};
  return {spec, runRecord};
}

}  // namespace plumb::cli
