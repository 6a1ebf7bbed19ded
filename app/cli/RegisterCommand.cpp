#include <QCommandLineParser>
#include <QJsonObject>
#include <QStringList>
#include <cstdio>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/RegisterJob.h"

namespace plumb::cli {

int registerCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  const RegistrationOptions defaults;
  const QCommandLineOption pack(QStringLiteral("pack"), QStringLiteral("Pack of the site."),
                                QStringLiteral("PACK"));
  const QCommandLineOption session(QStringLiteral("session"),
                                   QStringLiteral("StreamRecorder recording folder."),
                                   QStringLiteral("DIR"));
  const QCommandLineOption json(QStringLiteral("json"),
                                QStringLiteral("Print the result as JSON."));
  const QCommandLineOption threads(QStringLiteral("threads"),
                                   QStringLiteral("Worker threads (0: all cores)."),
                                   QStringLiteral("N"), QStringLiteral("0"));
  const QCommandLineOption record(
      QStringLiteral("record"),
      QStringLiteral("Append the attempt to the session's log, as the headset app does."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  parser.addOptions({pack, session, json, threads, record, quiet});
  parser.addOptions(engineOptions());
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Find the room and pose of a recorded sweep in a pack."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    if (!parser.isSet(pack) || !parser.isSet(session))
      throw Error(ErrorCode::InvalidArgument, {},
                  "usage: plumb register --pack PACK --session DIR");
    RegisterRequest request;
    request.packPath = parser.value(pack);
    request.sessionFolder = parser.value(session);
    request.threads = int(numberOption(parser, QStringLiteral("threads")));
    readEngineOptions(parser, request.options, request.fusion);
    request.recordToLog = parser.isSet(record);
    const RegisterOutcome outcome = runRegister(request, consoleProgress(parser.isSet(quiet)));
    const QJsonObject& s = outcome.summary;
    for (const std::string& w : outcome.recordingWarnings)
      std::fprintf(stderr, "plumb: warning: %s\n", w.c_str());
    if (parser.isSet(json)) {
      printJson(s);
    } else {
      const RegistrationResult& r = outcome.registration.result;
      printLine(QStringLiteral("Status: %1%2")
                    .arg(QString::fromLatin1(registrationStatusName(r.status)),
                         r.reason.empty()
                             ? QString()
                             : QStringLiteral(" (%1)").arg(QString::fromStdString(r.reason))));
      printLine(QStringLiteral("Room: %1 (workspace %2)   fitness %3   RMSE %4 m   margin %5")
                    .arg(QString::fromStdString(r.workspaceName))
                    .arg(r.workspace)
                    .arg(r.fitness, 0, 'f', 3)
                    .arg(r.inlierRmse, 0, 'f', 4)
                    .arg(r.margin, 0, 'f', 3));
      printLine(QStringLiteral("Registration: %1 ms (features %2 ms)")
                    .arg((outcome.registration.scan.seconds + r.totalSeconds) * 1000, 0, 'f', 0)
                    .arg(outcome.registration.scan.seconds * 1000, 0, 'f', 0));
      if (outcome.errorToTruth)
        printLine(QStringLiteral("Against truth.json: %1 cm, %2 deg")
                      .arg(outcome.errorToTruth->translationM * 100, 0, 'f', 2)
                      .arg(outcome.errorToTruth->rotationDeg, 0, 'f', 3));
    }
    return kExitOk;
  });
}

}  // namespace plumb::cli
