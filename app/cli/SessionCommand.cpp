#include <QJsonArray>
#include <QJsonObject>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/MarkerReplay.h"
#include "core/SessionInfo.h"
#include "core/SessionReplay.h"
#include "headset/pack/PackReader.h"

namespace plumb::cli {
namespace {

const PositionalSpec kFolder{"DIR", "The session folder."};

void printReplay(const QJsonObject& replay) {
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
                           .arg(toRecorded.value(QStringLiteral("translationM")).toDouble() * 100,
                                0, 'f', 2)
                           .arg(toRecorded.value(QStringLiteral("rotationDeg")).toDouble(), 0, 'f',
                                3)));
  }
  if (replay.contains(QStringLiteral("agrees")))
    printLine(replay.value(QStringLiteral("agrees")).toBool()
                  ? QStringLiteral("The desktop confirms the recorded registration.")
                  : QStringLiteral("DISAGREEMENT: the desktop's registration differs from the "
                                   "recorded one beyond tolerance."));
  else
    printLine(QStringLiteral("The session records no registration to compare with."));
}

int runReplayCommand(const Arguments& args) {
  ReplayRequest request;
  request.packPath = args.text("pack");
  request.sessionFolder = args.positional(0);
  request.firstFrame = args.integer("first-frame");
  request.lastFrame = args.integer("last-frame");
  request.step = args.integer("step");
  readEngineOptions(args, request.options, request.fusion);
  const QJsonObject replay = replaySession(request, consoleProgress(args.isSet("quiet")));
  return printOutcome(args, replay, [&] { printReplay(replay); });
}

void printMarkerReplay(const MarkerReplay& replay) {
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
    printLine(QStringLiteral("No marker pose: %1").arg(QString::fromStdString(replay.pose.reason)));
  if (replay.toDevice)
    printLine(QStringLiteral("Against the device's QR pose: %1 mm, %2 deg.")
                  .arg(replay.toDevice->translationM * 1000, 0, 'f', 1)
                  .arg(replay.toDevice->rotationDeg, 0, 'f', 2));
}

int runMarkersCommand(const Arguments& args) {
  const Pack pack = readPackFile(args.text("pack").toStdString());
  const MarkerReplay replay =
      replayMarkers(args.positional(0), pack.markers, consoleProgress(args.isSet("quiet")));
  return printOutcome(args, replay.summary, [&] { printMarkerReplay(replay); });
}

void printInfo(const QString& folder, const QJsonObject& info) {
  const QJsonObject log = info.value(QStringLiteral("log")).toObject();
  printLine(QStringLiteral("Session %1: %2 frames over %3 s, head path %4 m, %5 log records")
                .arg(folder)
                .arg(info.value(QStringLiteral("frames")).toInt())
                .arg(info.value(QStringLiteral("durationS")).toDouble(), 0, 'f', 1)
                .arg(info.value(QStringLiteral("headPathM")).toDouble(), 0, 'f', 2)
                .arg(log.value(QStringLiteral("records")).toInt()));
  for (const QJsonValue& w : info.value(QStringLiteral("warnings")).toArray())
    printLine(QStringLiteral("Warning: %1").arg(w.toString()));
}

int runInfoCommand(const Arguments& args) {
  const QJsonObject info = sessionInfo(args.positional(0), consoleProgress(args.isSet("quiet")));
  return printOutcome(args, info, [&] { printInfo(args.positional(0), info); });
}

}  // namespace

Command sessionInfoCommand() {
  CommandSpec spec{"session info",
                   "What a recorded session holds and what of it was recovered.",
                   {kFolder},
                   {jsonFlag(), quietFlag()}};
  return {spec, runInfoCommand};
}

Command sessionReplayCommand() {
  CommandSpec spec{
      "session replay",
      "Register a recorded session again, frame by frame, and compare with what it recorded.",
      {kFolder},
      std::vector<OptionSpec>{
          packOption("The pack to register against."),
          integer({"first-frame"}, "N", "Start at this frame.", "0"),
          integer({"last-frame"}, "N", "Stop at this frame (-1: the last).", "-1"),
          integer({"step"}, "N", "Frames between registrations.", "10"), jsonFlag(), quietFlag()} +
          engineOptions()};
  return {spec, runReplayCommand};
}

Command sessionMarkersCommand() {
  CommandSpec spec{"session markers",
                   "Find the pack's QR markers in a session's PV frames and the pose they give.",
                   {kFolder},
                   {packOption("The pack whose markers to look for."), jsonFlag(), quietFlag()}};
  return {spec, runMarkersCommand};
}

}  // namespace plumb::cli
