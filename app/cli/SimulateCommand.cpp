#include <QCommandLineParser>
#include <QStringList>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/SimulateJob.h"

namespace plumb::cli {

int simulateCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  const QCommandLineOption model(QStringLiteral("model"),
                                 QStringLiteral("Building model (the as-designed BIM)."),
                                 QStringLiteral("MODEL"));
  const QCommandLineOption pack(
      QStringLiteral("pack"), QStringLiteral("Pack of the model (its workspaces give the rooms)."),
      QStringLiteral("PACK"));
  const QCommandLineOption room(
      QStringLiteral("room"), QStringLiteral("Workspace index to stand in."), QStringLiteral("ID"));
  const QCommandLineOption pose(QStringLiteral("pose"),
                                QStringLiteral("Standing point and first gaze heading in the BIM "
                                               "frame: x,y,z,headingDeg (z at floor level)."),
                                QStringLiteral("X,Y,Z,H"));
  const QCommandLineOption heading(QStringLiteral("heading"),
                                   QStringLiteral("First gaze heading in degrees (BIM frame, from "
                                                  "+X, counter-clockwise); random by default."),
                                   QStringLiteral("DEG"));
  const QCommandLineOption deviations(
      QStringLiteral("deviations"),
      QStringLiteral("Deviation spec (JSON): clutter, removed and moved elements."),
      QStringLiteral("FILE"));
  const QCommandLineOption lut(
      QStringLiteral("lut"),
      QStringLiteral("A real 'Depth Long Throw_lut.bin' instead of the synthetic ray table."),
      QStringLiteral("FILE"));
  const QCommandLineOption seed(QStringLiteral("seed"),
                                QStringLiteral("Random seed (standing point, heading, noise)."),
                                QStringLiteral("S"), QStringLiteral("1"));
  const QCommandLineOption out({QStringLiteral("o"), QStringLiteral("output")},
                               QStringLiteral("Recording folder to write."), QStringLiteral("DIR"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print a JSON summary."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  const QCommandLineOption noPv(QStringLiteral("no-pv"),
                                QStringLiteral("Write no PV stream, even when the pack's markers "
                                               "are in view."));
  parser.addOptions(
      {model, pack, room, pose, heading, deviations, lut, seed, out, json, quiet, noPv});
  int exitCode = 0;
  if (!parseArguments(
          parser, arguments,
          QStringLiteral("Simulate a HoloLens 2 Long Throw sweep as a StreamRecorder recording."),
          exitCode))
    return exitCode;
  return runGuarded([&] {
    if (!parser.isSet(model) || !parser.isSet(pack) || !parser.isSet(out) ||
        parser.isSet(room) == parser.isSet(pose))
      throw Error(
          ErrorCode::InvalidArgument, {},
          "usage: plumb simulate --model MODEL --pack PACK (--room ID | --pose X,Y,Z,H) -o DIR");
    SimulateRequest request;
    request.modelPath = parser.value(model);
    request.packPath = parser.value(pack);
    request.deviationsPath = parser.value(deviations);
    request.lutPath = parser.value(lut);
    request.outputFolder = parser.value(out);
    request.renderMarkers = !parser.isSet(noPv);
    request.options.seed = std::uint64_t(numberOption(parser, QStringLiteral("seed")));
    if (parser.isSet(room)) {
      request.options.workspace = int(numberOption(parser, QStringLiteral("room")));
    } else {
      const QStringList parts = parser.value(pose).split(QLatin1Char(','));
      bool ok = parts.size() == 4;
      double v[4] = {0, 0, 0, 0};
      for (int k = 0; ok && k < 4; ++k) v[k] = parts[k].toDouble(&ok);
      if (!ok) throw Error(ErrorCode::InvalidArgument, {}, "--pose takes x,y,z,headingDeg");
      request.options.standingBim = Vec3d(v[0], v[1], v[2]);
      request.options.headingDeg = v[3];
    }
    if (parser.isSet(heading))
      request.options.headingDeg = numberOption(parser, QStringLiteral("heading"));
    const SimulateOutcome outcome = runSimulate(request, consoleProgress(parser.isSet(quiet)));
    if (parser.isSet(json)) {
      printJson(outcome.summary);
    } else {
      printLine(QStringLiteral("Recording: %1 (%2 frames)")
                    .arg(request.outputFolder)
                    .arg(outcome.simulation.recording.frames.size()));
      printLine(QStringLiteral("Truth: %1").arg(outcome.truthPath));
    }
    return kExitOk;
  });
}

}  // namespace plumb::cli
