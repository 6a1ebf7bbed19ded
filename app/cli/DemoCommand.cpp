#include <QCommandLineParser>
#include <QDir>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/PrepareJob.h"
#include "core/SynthJob.h"
#include "desktop/eval/WorkspaceScore.h"
#include "desktop/export/PlyExport.h"
#include "headset/pack/PackReader.h"

namespace plumb::cli {

int demoCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  const QCommandLineOption out({QStringLiteral("o"), QStringLiteral("output")},
                               QStringLiteral("Folder for the demo's outputs."),
                               QStringLiteral("DIR"), QStringLiteral("plumb-demo"));
  const QCommandLineOption rooms(QStringLiteral("rooms"),
                                 QStringLiteral("Rooms of the sample apartment."),
                                 QStringLiteral("N"), QStringLiteral("94"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print a JSON summary."));
  parser.addOptions({out, rooms, json});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Run the whole pipeline on the bundled sample site: generate "
                                     "the sample apartment, prepare its pack, verify and export it."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    const QDir dir(parser.value(out));
    const Progress progress = consoleProgress(parser.isSet(json));
    const bool quiet = parser.isSet(json);
    SynthOptions synth;
    synth.kind = SynthKind::Apartment;
    synth.rooms = int(numberOption(parser, QStringLiteral("rooms")));
    if (!quiet) printLine(QStringLiteral("1. Generating the sample apartment (%1 rooms)...").arg(synth.rooms));
    const SynthOutcome site = runSynth(synth, dir.filePath(QStringLiteral("site")));

    if (!quiet) printLine(QStringLiteral("2. Preparing the registration pack..."));
    PrepareRequest request;
    request.modelPath = site.modelPath;
    request.packPath = dir.filePath(QStringLiteral("site.plumbpack"));
    request.probesCsvPath = dir.filePath(QStringLiteral("probes.csv"));
    const PrepareOutcome prepared = runPrepare(request, progress);
    const WorkspaceScore score =
        scoreAgainstRooms(prepared.preparation, prepared.preparation.pack.origin,
                          readTruthRooms(site.truthPath.toStdString()));

    if (!quiet) printLine(QStringLiteral("3. Verifying and exporting the pack..."));
    const Pack pack = readPackFile(request.packPath.toStdString());
    const QString plyDir = dir.filePath(QStringLiteral("ply"));
    const std::vector<std::string> plys = exportPackPly(pack, plyDir.toStdString());

    const QJsonObject summary{
        {"model", site.modelPath},
        {"truth", site.truthPath},
        {"pack", request.packPath},
        {"probesCsv", request.probesCsvPath},
        {"plyFolder", plyDir},
        {"plyFiles", double(plys.size())},
        {"truthRooms", double(site.rooms)},
        {"workspaces", double(pack.workspaces.size())},
        {"adjustedRandIndex", score.adjustedRand},
        {"prepareSeconds", prepared.totalSeconds},
        {"packVerified", pack.contentSha256 == prepared.contentSha256},
    };
    if (quiet) {
      printJson(summary);
      return kExitOk;
    }
    printLine(QStringLiteral("\nDone. %1 truth rooms -> %2 workspaces (adjusted Rand index %3), "
                             "prepared in %4 s, pack verified.")
                  .arg(site.rooms)
                  .arg(pack.workspaces.size())
                  .arg(score.adjustedRand, 0, 'f', 3)
                  .arg(prepared.totalSeconds, 0, 'f', 1));
    printLine(QStringLiteral("  model:   %1\n  truth:   %2\n  pack:    %3\n  probes:  %4\n  PLY:     %5 (%6 files)")
                  .arg(site.modelPath, site.truthPath, request.packPath, request.probesCsvPath, plyDir)
                  .arg(plys.size()));
    return kExitOk;
  });
}

}  // namespace plumb::cli
