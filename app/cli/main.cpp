// plumb: the command line of Plumb. Each subcommand calls the same app/core functions as
// Plumb Studio.

#include <unistd.h>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QGuiApplication>

#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>

#include "cli/CliSupport.h"
#include "cli/Commands.h"

namespace {

void printUsage() {
  std::printf(
      "Usage: plumb <command> [options]\n\n"
      "Commands:\n"
      "  synth apartment|lab -o DIR   generate a building (model.glb + truth.json)\n"
      "  prepare MODEL -o PACK        build a registration pack from a building model\n"
      "  inspect PACK                 print a pack's manifest and verify its hash\n"
      "  export PACK --ply DIR        write the pack's point clouds as PLY files\n"
      "  simulate --model M --pack P --room ID -o DIR\n"
      "                               simulate a HoloLens 2 depth sweep (StreamRecorder layout)\n"
      "  register --pack P --session DIR\n"
      "  review --pack P --model M --session DIR [--tolerance PRESET]\n"
      "         [--pdf F] [--csv F] [--bcf F] [--bcf3 F] [--ply F] [--json]\n"
      "  session info DIR [--json] | session replay DIR --pack P\n"
      "                               find the room and pose of a recorded sweep\n"
      "  bench registration --pack P --model M --trials N\n"
      "                               success, errors and times on simulated sweeps\n"
      "  device add NAME --url URL --user U [--trust-on-first-use] | device list | device remove "
      "NAME\n"
      "                               the headsets Plumb talks to (Windows Device Portal)\n"
      "  push PACK --device NAME      push a pack and wait until the headset activates it\n"
      "  sessions --device NAME [--json] [--delete SESSION]\n"
      "  pull SESSION --device NAME -o DIR [--delete-after]\n"
      "                               copy a recorded session and verify it\n"
      "  record --device NAME [--workspace N]\n"
      "                               emulator only: a scripted session on plumb-headset\n"
      "  markers add|list|remove|sheet PACK ...\n"
      "                               QR markers on the model, and their printable sheet\n"
      "  demo                         run the whole pipeline on the bundled sample site\n\n"
      "Run 'plumb <command> --help' for a command's options.\n");
}

}  // namespace

int main(int argc, char** argv) {
  // `review`, `demo` and `markers` (its sheet) draw PDF pages and snapshots: Qt's GUI module,
  // on the offscreen platform unless the user chose one (no display is needed).
  const bool renders =
      argc > 1 && (std::strcmp(argv[1], "review") == 0 || std::strcmp(argv[1], "demo") == 0 ||
                   std::strcmp(argv[1], "markers") == 0);
  if (renders && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  // Qt wants a runtime folder even offscreen; where the session has none (a service, a
  // container, CI) it gets a private one rather than a warning on every run.
  if (renders && qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
    const QByteArray runtime =
        QDir::tempPath().toLocal8Bit() + "/plumb-runtime-" + QByteArray::number(getuid());
    QDir().mkpath(QString::fromLocal8Bit(runtime));
    QFile::setPermissions(QString::fromLocal8Bit(runtime),
                          QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    qputenv("XDG_RUNTIME_DIR", runtime);
  }
  // QGuiApplication takes options of its own out of the command line (`-session`, which
  // `--session DIR` would be read as): it gets only the program's name, and the arguments are
  // read from argv below.
  int qtArgc = 1;
  std::unique_ptr<QCoreApplication> app = renders ? std::make_unique<QGuiApplication>(qtArgc, argv)
                                                  : std::make_unique<QCoreApplication>(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("plumb"));
  QCoreApplication::setApplicationVersion(QStringLiteral(PLUMB_VERSION_STRING));
  QStringList args;
  for (int i = 0; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  if (args.size() < 2 || args[1] == QLatin1String("--help") || args[1] == QLatin1String("-h")) {
    printUsage();
    return args.size() < 2 ? plumb::cli::kExitUsage : plumb::cli::kExitOk;
  }
  if (args[1] == QLatin1String("--version")) {
    std::printf("plumb %s\n", PLUMB_VERSION_STRING);
    return 0;
  }
  const std::map<QString, std::function<int(const QStringList&)>> commands = {
      {QStringLiteral("synth"), plumb::cli::synthCommand},
      {QStringLiteral("prepare"), plumb::cli::prepareCommand},
      {QStringLiteral("inspect"), plumb::cli::inspectCommand},
      {QStringLiteral("export"), plumb::cli::exportCommand},
      {QStringLiteral("demo"), plumb::cli::demoCommand},
      {QStringLiteral("simulate"), plumb::cli::simulateCommand},
      {QStringLiteral("register"), plumb::cli::registerCommand},
      {QStringLiteral("review"), plumb::cli::reviewCommand},
      {QStringLiteral("session"), plumb::cli::sessionCommand},
      {QStringLiteral("bench"), plumb::cli::benchCommand},
      {QStringLiteral("device"), plumb::cli::deviceCommand},
      {QStringLiteral("push"), plumb::cli::pushCommand},
      {QStringLiteral("sessions"), plumb::cli::sessionsCommand},
      {QStringLiteral("pull"), plumb::cli::pullCommand},
      {QStringLiteral("record"), plumb::cli::recordCommand},
      {QStringLiteral("markers"), plumb::cli::markersCommand},
  };
  const auto it = commands.find(args[1]);
  if (it == commands.end()) {
    std::fprintf(stderr, "plumb: unknown command '%s'\n\n", qPrintable(args[1]));
    printUsage();
    return plumb::cli::kExitUsage;
  }
  QStringList rest = args.mid(1);
  rest[0] = QStringLiteral("plumb ") + args[1];
  return it->second(rest);
}
