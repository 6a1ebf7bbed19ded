#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/MarkerReplay.h"
#include "core/SessionInfo.h"
#include "core/SessionReplay.h"
#include "headset/pack/PackReader.h"

namespace plumb::cli {

int sessionCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(
      QStringLiteral("info|replay|markers"),
      QStringLiteral("What to do: info, or replay or markers (both need --pack)."));
  parser.addPositionalArgument(QStringLiteral("DIR"), QStringLiteral("The session folder."));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  const QCommandLineOption pack(QStringLiteral("pack"),
                                QStringLiteral("replay: the pack to register against."),
                                QStringLiteral("PACK"));
  const QCommandLineOption first(QStringLiteral("first-frame"),
                                 QStringLiteral("replay: start at this frame."),
                                 QStringLiteral("N"), QStringLiteral("0"));
  const QCommandLineOption last(QStringLiteral("last-frame"),
                                QStringLiteral("replay: stop at this frame (-1: the last)."),
                                QStringLiteral("N"), QStringLiteral("-1"));
  const QCommandLineOption step(QStringLiteral("step"),
                                QStringLiteral("replay: frames between registrations."),
                                QStringLiteral("N"), QStringLiteral("10"));
  parser.addOptions({json, quiet, pack, first, last, step});
  parser.addOptions(engineOptions());
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("What a recorded session holds and what was recovered."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    const QStringList args = parser.positionalArguments();
    if (args.size() == 2 && args[0] == QLatin1String("replay")) {
      if (!parser.isSet(pack))
        throw Error(ErrorCode::InvalidArgument, {},
                    "usage: plumb session replay DIR --pack PACK [--first-frame N] "
                    "[--last-frame N] [--step N] [engine options] [--json]");
      ReplayRequest request;
      request.packPath = parser.value(pack);
      request.sessionFolder = args[1];
      request.firstFrame = int(numberOption(parser, QStringLiteral("first-frame")));
      request.lastFrame = int(numberOption(parser, QStringLiteral("last-frame")));
      request.step = int(numberOption(parser, QStringLiteral("step")));
      readEngineOptions(parser, request.options, request.fusion);
      const QJsonObject replay = replaySession(request, consoleProgress(parser.isSet(quiet)));
      if (parser.isSet(json)) {
        printJson(replay);
      } else {
        for (const QJsonValue& v : replay.value(QStringLiteral("steps")).toArray()) {
          const QJsonObject st = v.toObject();
          const QJsonObject toRecorded = st.value(QStringLiteral("toRecorded")).toObject();
          printLine(
              QStringLiteral("frame %1 (%2 s): %3 %4%5")
                  .arg(st.value(QStringLiteral("frame")).toInt(), 3)
                  .arg(st.value(QStringLiteral("timeS")).toDouble(), 5, 'f', 1)
                  .arg(st.value(QStringLiteral("status")).toString(),
                       st.value(QStringLiteral("workspaceName")).toString(),
                       toRecorded.isEmpty()
                           ? QString()
                           : QStringLiteral(", %1 cm / %2 deg from the recorded pose")
                                 .arg(toRecorded.value(QStringLiteral("translationM")).toDouble() *
                                          100,
                                      0, 'f', 2)
                                 .arg(toRecorded.value(QStringLiteral("rotationDeg")).toDouble(), 0,
                                      'f', 3)));
        }
        if (replay.contains(QStringLiteral("agrees")))
          printLine(
              replay.value(QStringLiteral("agrees")).toBool()
                  ? QStringLiteral("The desktop confirms the recorded registration.")
                  : QStringLiteral("DISAGREEMENT: the desktop's registration differs from the "
                                   "recorded one beyond tolerance."));
        else
          printLine(QStringLiteral("The session records no registration to compare with."));
      }
      return kExitOk;
    }
    if (args.size() == 2 && args[0] == QLatin1String("markers")) {
      if (!parser.isSet(pack))
        throw Error(ErrorCode::InvalidArgument, {}, "usage: plumb session markers DIR --pack PACK");
      const Pack markersPack = readPackFile(parser.value(pack).toStdString());
      const MarkerReplay replay =
          replayMarkers(args[1], markersPack.markers, consoleProgress(parser.isSet(quiet)));
      if (parser.isSet(json)) {
        printJson(replay.summary);
        return kExitOk;
      }
      printLine(QStringLiteral("%1 PV frames, %2 marker detections.")
                    .arg(replay.pvFrames)
                    .arg(replay.detections.size()));
      for (const MarkerResidual& r : replay.pose.residuals)
        printLine(QStringLiteral("  %1: %2 mm from the combined pose%3")
                      .arg(QString::fromStdString(r.id))
                      .arg(r.residualM * 1000, 0, 'f', 1)
                      .arg(r.rejected ? QStringLiteral(", rejected") : QString()));
      if (replay.pose.found)
        printLine(QStringLiteral("Marker pose from %1 detection(s).").arg(replay.pose.used));
      else
        printLine(
            QStringLiteral("No marker pose: %1").arg(QString::fromStdString(replay.pose.reason)));
      if (replay.toDevice)
        printLine(QStringLiteral("Against the device's QR pose: %1 mm, %2 deg.")
                      .arg(replay.toDevice->translationM * 1000, 0, 'f', 1)
                      .arg(replay.toDevice->rotationDeg, 0, 'f', 2));
      return kExitOk;
    }
    if (args.size() != 2 || args[0] != QLatin1String("info"))
      throw Error(ErrorCode::InvalidArgument, {},
                  "usage: plumb session info DIR [--json] | plumb session replay DIR --pack PACK "
                  "| plumb session markers DIR --pack PACK");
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
