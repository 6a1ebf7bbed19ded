// `plumb device`, `push`, `sessions`, `pull` and `record`: the desktop's side of the link to a
// headset (or to plumb-headset, which serves the same Device Portal).

#include <termios.h>
#include <unistd.h>

#include <QCommandLineParser>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>
#include <QUrl>
#include <cstdio>
#include <memory>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "device/DeviceError.h"
#include "device/DeviceLink.h"

namespace plumb::cli {
namespace {

using device::DeviceError;
using device::DeviceProfile;
using device::PortalClient;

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
  const QString typed =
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

QCommandLineOption deviceOption() {
  return {QStringLiteral("device"), QStringLiteral("The device (see plumb device list)."),
          QStringLiteral("NAME")};
}

QString requiredDevice(const QCommandLineParser& parser, const char* usage) {
  if (!parser.isSet(QStringLiteral("device")))
    throw Error(ErrorCode::InvalidArgument, {}, std::string("usage: ") + usage);
  return parser.value(QStringLiteral("device"));
}

int addDevice(const QCommandLineParser& parser, const QStringList& args) {
  if (args.size() != 2 || !parser.isSet(QStringLiteral("url")) ||
      !parser.isSet(QStringLiteral("user")))
    throw Error(ErrorCode::InvalidArgument, {},
                "usage: plumb device add NAME --url URL --user U [--trust-on-first-use]");
  DeviceProfile profile{
      args[1], parser.value(QStringLiteral("url")), parser.value(QStringLiteral("user")), {}};
  const QUrl url(profile.url);
  const bool loopback =
      url.host() == QLatin1String("127.0.0.1") || url.host() == QLatin1String("localhost");
  if (!url.isValid() ||
      (url.scheme() != QLatin1String("https") && url.scheme() != QLatin1String("http")))
    throw Error(ErrorCode::InvalidArgument, {}, "--url wants https://ADDRESS[:PORT]");
  if (url.scheme() == QLatin1String("http") && !loopback)
    throw Error(
        ErrorCode::InvalidArgument, {},
        "plain HTTP only reaches a headset over USB (127.0.0.1); use https:// on a network");
  // Connect once: checks the address and the credentials, and trusts the certificate.
  PortalClient client(profile, devicePassword(profile),
                      trustPrompt(parser.isSet(QStringLiteral("trust-on-first-use"))));
  const QString package = client.packageFullName();
  device::saveProfile(client.profile());
  printLine(
      QStringLiteral("Added %1 (%2): the Plumb app is %3").arg(profile.name, profile.url, package));
  if (!client.profile().fingerprint.isEmpty())
    printLine(QStringLiteral("Certificate SHA-256 %1 (pinned)").arg(client.profile().fingerprint));
  return kExitOk;
}

}  // namespace

int deviceCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("add|list|remove"), QStringLiteral("What to do."));
  parser.addPositionalArgument(QStringLiteral("NAME"), QStringLiteral("The device's name."));
  const QCommandLineOption url(QStringLiteral("url"),
                               QStringLiteral("Device Portal address (https://IP, or "
                                              "http://127.0.0.1:10080 over USB)."),
                               QStringLiteral("URL"));
  const QCommandLineOption user(QStringLiteral("user"), QStringLiteral("Device Portal user."),
                                QStringLiteral("U"));
  const QCommandLineOption tofu(QStringLiteral("trust-on-first-use"),
                                QStringLiteral("Trust the certificate the device presents now "
                                               "without asking (for scripts)."));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  parser.addOptions({url, user, tofu, json});
  int exitCode = 0;
  if (!parseArguments(parser, arguments, QStringLiteral("The headsets Plumb talks to."), exitCode))
    return exitCode;
  return runGuarded([&] {
    const QStringList args = parser.positionalArguments();
    if (!args.isEmpty() && args[0] == QLatin1String("add")) return addDevice(parser, args);
    if (args.size() == 2 && args[0] == QLatin1String("remove")) {
      if (!device::removeProfile(args[1]))
        throw DeviceError(DeviceError::Kind::NotFound,
                          QStringLiteral("no device named '%1'").arg(args[1]));
      printLine(QStringLiteral("Removed %1").arg(args[1]));
      return kExitOk;
    }
    if (args.size() == 1 && args[0] == QLatin1String("list")) {
      QJsonArray list;
      for (const DeviceProfile& p : device::loadProfiles()) {
        list.append(QJsonObject{{"name", p.name},
                                {"url", p.url},
                                {"user", p.user},
                                {"certificateSha256", p.fingerprint}});
        if (!parser.isSet(json))
          printLine(
              QStringLiteral("%1  %2  user %3  %4")
                  .arg(p.name, p.url, p.user,
                       p.fingerprint.isEmpty()
                           ? QStringLiteral("(certificate not trusted yet)")
                           : QStringLiteral("certificate ") + p.fingerprint.left(23) + "..."));
      }
      if (parser.isSet(json)) printJson(QJsonObject{{"devices", list}});
      return kExitOk;
    }
    throw Error(
        ErrorCode::InvalidArgument, {},
        "usage: plumb device add NAME --url URL --user U | device list | device remove NAME");
  });
}

int pushCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("PACK"), QStringLiteral("The pack to push."));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  parser.addOptions({deviceOption(), json, quiet});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Push a pack to a headset and wait until it is active."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    const QString name = requiredDevice(parser, "plumb push PACK --device NAME");
    if (parser.positionalArguments().size() != 1)
      throw Error(ErrorCode::InvalidArgument, {}, "usage: plumb push PACK --device NAME");
    Connection c = connect(name);
    const device::PushOutcome out = device::pushPack(*c.client, parser.positionalArguments()[0],
                                                     consoleProgress(parser.isSet(quiet)));
    c.save();
    if (parser.isSet(json)) {
      printJson({{"device", name},
                 {"pack", parser.positionalArguments()[0]},
                 {"sha256", out.sha256},
                 {"contentSha256", out.contentSha256},
                 {"bytes", double(out.bytes)},
                 {"attempts", out.attempts},
                 {"active", true}});
    } else {
      printLine(
          QStringLiteral("%1 is active on %2 (SHA-256 %3, %4, %5 attempt(s))")
              .arg(parser.positionalArguments()[0], name, out.sha256.left(16), megabytes(out.bytes))
              .arg(out.attempts));
    }
    return kExitOk;
  });
}

int sessionsCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption remove(QStringLiteral("delete"),
                                  QStringLiteral("Delete this session from the headset."),
                                  QStringLiteral("SESSION"));
  parser.addOptions({deviceOption(), json, remove});
  int exitCode = 0;
  if (!parseArguments(parser, arguments, QStringLiteral("The sessions recorded on a headset."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    const QString name =
        requiredDevice(parser, "plumb sessions --device NAME [--json] [--delete SESSION]");
    Connection c = connect(name);
    if (parser.isSet(remove)) {
      device::deleteSession(*c.client, parser.value(remove));
      c.save();
      printLine(QStringLiteral("Deleted session %1 from %2").arg(parser.value(remove), name));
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
      if (!parser.isSet(json))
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
    if (parser.isSet(json))
      printJson({{"device", name}, {"sessions", list}});
    else if (sessions.isEmpty())
      printLine(QStringLiteral("No sessions on %1").arg(name));
    return kExitOk;
  });
}

int pullCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("SESSION"), QStringLiteral("The session to pull."));
  const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")},
                                  QStringLiteral("Folder to write the session into."),
                                  QStringLiteral("DIR"));
  const QCommandLineOption removeAfter(QStringLiteral("delete-after"),
                                       QStringLiteral("Delete it from the headset once verified."));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  parser.addOptions({deviceOption(), output, removeAfter, json, quiet});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Copy a recorded session from a headset and verify it."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    const char* usage = "plumb pull SESSION --device NAME -o DIR [--delete-after]";
    const QString name = requiredDevice(parser, usage);
    if (parser.positionalArguments().size() != 1 || !parser.isSet(output))
      throw Error(ErrorCode::InvalidArgument, {}, std::string("usage: ") + usage);
    const QString session = parser.positionalArguments()[0];
    Connection c = connect(name);
    const device::PullOutcome out = device::pullSession(*c.client, session, parser.value(output),
                                                        consoleProgress(parser.isSet(quiet)));
    if (parser.isSet(removeAfter)) device::deleteSession(*c.client, session);
    c.save();
    if (parser.isSet(json)) {
      printJson({{"device", name},
                 {"session", session},
                 {"folder", out.folder},
                 {"files", out.files},
                 {"bytes", double(out.bytes)},
                 {"retries", out.retries},
                 {"verified", true},
                 {"deletedFromDevice", parser.isSet(removeAfter)}});
    } else {
      printLine(QStringLiteral("Pulled %1 into %2: %3 files, %4, verified")
                    .arg(session, out.folder)
                    .arg(out.files)
                    .arg(megabytes(out.bytes)));
    }
    return kExitOk;
  });
}

int recordCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  const QCommandLineOption workspace(QStringLiteral("workspace"),
                                     QStringLiteral("Room of the pack to stand in."),
                                     QStringLiteral("N"), QStringLiteral("0"));
  const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Simulation seed."),
                                QStringLiteral("S"), QStringLiteral("1"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  parser.addOptions({deviceOption(), workspace, seed, json});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Emulator only: run a scripted session on plumb-headset "
                                     "(walk into a room of its as-built scene, capture, register, "
                                     "record)."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    const QString name =
        requiredDevice(parser, "plumb record --device NAME [--workspace N] [--seed S]");
    Connection c = connect(name);
    const QJsonObject session = device::recordScriptedSession(
        *c.client, int(numberOption(parser, QStringLiteral("workspace"))),
        quint64(numberOption(parser, QStringLiteral("seed"))));
    c.save();
    if (parser.isSet(json))
      printJson(session);
    else
      printLine(QStringLiteral("Recorded session %1 (registration %2, workspace %3)")
                    .arg(session.value(QStringLiteral("name")).toString(),
                         session.value(QStringLiteral("registration")).toString())
                    .arg(session.value(QStringLiteral("workspace")).toInt()));
    return kExitOk;
  });
}

}  // namespace plumb::cli
