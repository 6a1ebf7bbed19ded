// plumb: the command line of Plumb. Each subcommand calls the same app/core functions as
// Plumb Studio.

#include <unistd.h>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QGuiApplication>

#include <cstdio>
#include <cstring>
#include <memory>

#include "cli/Commands.h"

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
  if (args.size() > 1 && args[1] == QLatin1String("--version")) {
    std::printf("plumb %s\n", PLUMB_VERSION_STRING);
    return 0;
  }
  return plumb::cli::runPlumb(args.mid(1));
}
