#include <QDir>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/PrepareJob.h"
#include "core/RegisterJob.h"
#include "core/ReviewJob.h"
#include "core/SimulateJob.h"
#include "core/SynthJob.h"
#include "desktop/eval/WorkspaceScore.h"
#include "desktop/export/PlyExport.h"
#include "headset/common/AtomicFile.h"
#include "headset/pack/PackReader.h"
#include "report/ReviewExport.h"

namespace plumb::cli {
namespace {

// The sweep stands in the first room that is not a corridor (corridors are the hardest case and
// get their own benchmark trials).
int firstRoom(const Pack& pack) {
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w)
    if (pack.workspaces[w].name.find("Corridor") == std::string::npos) return int(w);
  return 0;
}

// Reviews the registered session against the model into review.pdf and elements.csv.
QJsonObject reviewSession(const QDir& dir, const QString& modelPath,
                          const RegisterRequest& registration, const Progress& progress) {
  const QString pdfPath = dir.filePath(QStringLiteral("review.pdf"));
  const QString csvPath = dir.filePath(QStringLiteral("elements.csv"));
  ReviewRequest review;
  review.modelPath = modelPath;
  review.registration = registration;
  review.registration.recordToLog = false;
  const ReviewOutcome reviewed = runReview(review, progress);
  ReviewReportOptions report;
  report.modelPath = modelPath.toStdString();
  report.sessionFolder = registration.sessionFolder.toStdString();
  report.siteName = "Plumb sample apartment";
  exportReview(
      reviewed,
      {{ReviewFormat::Csv, csvPath.toStdString()}, {ReviewFormat::Pdf, pdfPath.toStdString()}},
      report, progress);
  return QJsonObject{{"pdf", pdfPath},
                     {"csv", csvPath},
                     {"byStatus", reviewed.summary.value(QStringLiteral("byStatus"))}};
}

int runDemo(const Arguments& args) {
  const QDir dir(args.text("output"));
  const Progress progress = consoleProgress(args.isSet("json"));
  const bool quiet = args.isSet("json");
  SynthOptions synth;
  synth.kind = SynthKind::Apartment;
  synth.rooms = args.integer("rooms");
  if (!quiet)
    printLine(QStringLiteral("1. Generating the sample apartment (%1 rooms)...").arg(synth.rooms));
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

  const int sweepRoom = firstRoom(pack);
  if (!quiet)
    printLine(QStringLiteral("4. Simulating a HoloLens 2 sweep in '%1' and registering it...")
                  .arg(QString::fromStdString(pack.workspaces[std::size_t(sweepRoom)].name)));
  SimulateRequest simulate;
  simulate.modelPath = site.modelPath;
  simulate.packPath = request.packPath;
  simulate.outputFolder = dir.filePath(QStringLiteral("session"));
  simulate.options.workspace = sweepRoom;
  runSimulate(simulate, progress);
  RegisterRequest registration;
  registration.packPath = request.packPath;
  registration.sessionFolder = simulate.outputFolder;
  registration.recordToLog = true;  // as the headset app does
  const RegisterOutcome registered = runRegister(registration, progress);
  const RegistrationResult& r = registered.registration.result;
  const double registerMs = (registered.registration.scan.seconds + r.totalSeconds) * 1000;

  // The coordinator's side: the recorded session reviewed against the model.
  QJsonObject reviewSummary;
  if (r.status == RegistrationStatus::Registered) {
    if (!quiet) printLine(QStringLiteral("5. Reviewing the session against the model..."));
    reviewSummary = reviewSession(dir, site.modelPath, registration, progress);
  }

  const QJsonObject summary{
      {"session", simulate.outputFolder},
      {"registration", registered.summary},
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
      {"review", reviewSummary},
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
  printLine(
      QStringLiteral("Sweep in '%1': %2 as '%3', %4 ms, error %5 cm / %6 deg against the truth.")
          .arg(QString::fromStdString(pack.workspaces[std::size_t(sweepRoom)].name),
               QString::fromLatin1(registrationStatusName(r.status)),
               QString::fromStdString(r.workspaceName))
          .arg(registerMs, 0, 'f', 0)
          .arg(registered.errorToTruth ? registered.errorToTruth->translationM * 100 : -1.0, 0, 'f',
               2)
          .arg(registered.errorToTruth ? registered.errorToTruth->rotationDeg : -1.0, 0, 'f', 3));
  printLine(
      QStringLiteral("  model:   %1\n  truth:   %2\n  pack:    %3\n  probes:  %4\n  PLY:     %5 "
                     "(%6 files)\n  session: %7")
          .arg(site.modelPath, site.truthPath, request.packPath, request.probesCsvPath, plyDir)
          .arg(plys.size())
          .arg(simulate.outputFolder));
  if (!reviewSummary.isEmpty())
    printLine(QStringLiteral("  review:  %1 (PDF), %2 (one row per element)")
                  .arg(reviewSummary.value(QStringLiteral("pdf")).toString(),
                       reviewSummary.value(QStringLiteral("csv")).toString()));
  return kExitOk;
}

}  // namespace

Command demoCommand() {
  CommandSpec spec{
      "demo",
      "Run the whole pipeline on the bundled sample site: generate the sample apartment, prepare "
      "its pack, verify and export it, simulate a headset sweep in one room, register it and "
      "review it against the model.",
      {},
      {path({"o", "output"}, "DIR", "Folder for the demo's outputs.", "plumb-demo"),
       integer({"rooms"}, "N", "Rooms of the sample apartment.", "94"),
       jsonFlag("Print a JSON summary.")}};
  return {spec, runDemo};
}

}  // namespace plumb::cli
