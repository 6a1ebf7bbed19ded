#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/SessionInfo.h"

namespace plumb::cli {

int sessionCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("info"), QStringLiteral("What to do: info."));
  parser.addPositionalArgument(QStringLiteral("DIR"), QStringLiteral("The session folder."));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  parser.addOptions({json, quiet});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("What a recorded session holds and what was recovered."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    const QStringList args = parser.positionalArguments();
    if (args.size() != 2 || args[0] != QLatin1String("info"))
      throw Error(ErrorCode::InvalidArgument, {}, "usage: plumb session info DIR [--json]");
    const QJsonObject info = sessionInfo(args[1], consoleProgress(parser.isSet(quiet)));
    if (parser.isSet(json)) {
      printJson(info);
      return kExitOk;
    }
    const QJsonObject log = info.value(QStringLiteral("log")).toObject();
    printLine(QStringLiteral("Session %1: %2 frames over %3 s, head path %4 m, %5 log records")
                  .arg(args[1])
                  .arg(info.value(QStringLiteral("frames")).toInt())
                  .arg(info.value(QStringLiteral("durationS")).toDouble(), 0, 'f', 1)
                  .arg(info.value(QStringLiteral("headPathM")).toDouble(), 0, 'f', 2)
                  .arg(log.value(QStringLiteral("records")).toInt()));
    for (const QJsonValue& w : info.value(QStringLiteral("warnings")).toArray())
      printLine(QStringLiteral("Warning: %1").arg(w.toString()));
    return kExitOk;
  });
}

}  // namespace plumb::cli
