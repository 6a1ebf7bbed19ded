#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/PoseFile.h"
#include "core/ReviewJob.h"
#include "core/WalkReviewJob.h"
#include "report/CoordinatorBcf.h"
#include "report/ReviewExport.h"

namespace plumb::cli {
namespace {

void printFindings(const ReviewOutcome& outcome) {
  const QJsonObject byStatus = outcome.summary.value(QStringLiteral("byStatus")).toObject();
  for (auto it = byStatus.begin(); it != byStatus.end(); ++it)
    printLine(QStringLiteral("%1: %2").arg(it.key()).arg(it.value().toInt()));
  for (std::size_t e = 0; e < outcome.elements.size(); ++e) {
    const ElementReview& r = outcome.elements[e];
    if (r.status != ElementStatus::OutOfTolerance && r.status != ElementStatus::Missing) continue;
    const ModelElement& m = outcome.model.elements[e];
    printLine(QStringLiteral("  %1 %2 (%3): %4, %5 mm")
                  .arg(QString::fromStdString(m.type), QString::fromStdString(m.name),
                       QString::fromStdString(m.globalId),
                       QString::fromLatin1(elementStatusName(r.status)))
                  .arg(r.positionDeviationM * 1000, 0, 'f', 1));
  }
  for (const UnexpectedCluster& c : outcome.unexpected) {
    const Vec3d centre = c.centroid.cast<double>() + outcome.model.origin;
    printLine(QStringLiteral("  unexpected object: %1 points, %2 m tall, at (%3, %4, %5)")
                  .arg(c.points)
                  .arg(c.boundsMax.z() - c.boundsMin.z(), 0, 'f', 2)
                  .arg(centre.x(), 0, 'f', 2)
                  .arg(centre.y(), 0, 'f', 2)
                  .arg(centre.z(), 0, 'f', 2));
  }
}

// What the reports and the BCF update say of who, where and how: one set for both.
ReviewReportOptions reportOptions(const Arguments& args, const ReviewRequest& request) {
  ReviewReportOptions report;
  report.modelPath = request.modelPath.toStdString();
  report.sessionFolder = request.registration.sessionFolder.toStdString();
  report.siteName = args.text("site").toStdString();
  if (args.isSet("author")) report.author = args.text("author").toStdString();
  if (args.isSet("bcf3-colour")) report.bcf3Colouring = Bcf3Colouring::SchemaColour;
  return withDefaults(report);
}

void writeReports(const Arguments& args, const ReviewRequest& request, const ReviewOutcome& outcome,
                  const Progress& progress) {
  std::vector<ReviewExport> exports;
  const bool updating = args.isSet("bcf-in");  // then --bcf and --bcf3 name the update's versions
  const std::pair<const char*, ReviewFormat> options[] = {{"csv", ReviewFormat::Csv},
                                                          {"ply", ReviewFormat::Ply},
                                                          {"bcf", ReviewFormat::Bcf21},
                                                          {"bcf3", ReviewFormat::Bcf30},
                                                          {"pdf", ReviewFormat::Pdf}};
  for (const auto& [name, format] : options) {
    const bool bcf = format == ReviewFormat::Bcf21 || format == ReviewFormat::Bcf30;
    if (args.isSet(name) && !(bcf && updating))
      exports.push_back({format, args.text(name).toStdString()});
  }
  exportReview(outcome, exports, reportOptions(args, request), progress);
}

// The coordinator's archive or folder of archives (--bcf-in), brought up to date with this
// review: to --bcf-out in its own version, to --bcf as 2.1, to --bcf3 as 3.0.
QJsonObject updateCoordinatorArchives(const Arguments& args, const ReviewRequest& request,
                                      const ReviewOutcome& outcome) {
  CoordinatorBcfRequest update;
  update.input = args.text("bcf-in").toStdString();
  const std::pair<const char*, std::optional<BcfVersion>> outputs[] = {
      {"bcf-out", std::nullopt}, {"bcf", BcfVersion::V2_1}, {"bcf3", BcfVersion::V3_0}};
  for (const auto& [name, version] : outputs)
    if (args.isSet(name)) update.outputs.push_back({args.text(name).toStdString(), version});
  update.update.date = isoUtcNow();
  update.update.sessionName =
      QFileInfo(request.registration.sessionFolder).fileName().toStdString();
  update.update.closeVerified = args.isSet("close-verified");
  const CoordinatorBcfResult r =
      updateCoordinatorBcf(update, outcome, reportOptions(args, request));
  const BcfUpdateSummary& s = r.summary;
  if (!args.isSet("json"))
    for (const std::string& n : r.notes) printLine(QString::fromStdString("BCF: " + n));
  QJsonArray inputs, written, said;
  for (const std::string& in : r.inputs) inputs.append(QString::fromStdString(in));
  for (const auto& [path, version] : r.written)
    written.append(QJsonObject{{"path", QString::fromStdString(path)},
                               {"version", QString::fromStdString(version)}});
  for (const std::string& n : r.notes) said.append(QString::fromStdString(n));
  return {{"verified", s.verified}, {"stillOut", s.stillOut},
          {"added", s.added},       {"matchedByPlace", s.matchedByPlace},
          {"closed", s.closed},     {"closedStatus", QString::fromStdString(s.closedStatus)},
          {"inputs", inputs},       {"topicsInSeveral", r.topicsInSeveral},
          {"written", written},     {"notes", said}};
}

// A walk's review: the rooms it entered, how much of it had a pose, and, against a
// simulator's truth, how many verdicts agree with the review from the true poses.
void printWalkReview(const WalkReviewOutcome& outcome) {
  QStringList rooms;
  for (const WalkRoomVisit& r : outcome.walk.walk.rooms) rooms << QString::fromStdString(r.name);
  printLine(QStringLiteral("walk: %1 of %2 frames reviewed with the walk's pose; rooms visited: %3")
                .arg(outcome.framesPlaced)
                .arg(outcome.framesPlaced + outcome.framesWithoutPose)
                .arg(rooms.isEmpty() ? QStringLiteral("none") : rooms.join(QStringLiteral(", "))));
  if (outcome.verdicts)
    printLine(QStringLiteral("against the true poses: %1 of %2 elements seen have the same verdict")
                  .arg(outcome.verdicts->same)
                  .arg(outcome.verdicts->elements));
  printFindings(outcome.review);
}

int runReviewWalkCommand(const Arguments& args, const ReviewRequest& request) {
  if (request.manualPose)
    throw UsageError("--pose-file places one sweep; a walk's frames each have their own pose");
  if (args.isSet("bcf-in"))
    throw UsageError("--bcf-in updates archives from a sweep's review, not yet from a walk's");
  const Progress progress = consoleProgress(args.isSet("quiet"));
  WalkReviewOptions options;
  options.refine = !args.isSet("no-refine");
  const WalkReviewOutcome outcome = runReviewWalk(request, options, progress);
  writeReports(args, request, outcome.review, progress);
  return printOutcome(args, outcome.review.summary, [&] { printWalkReview(outcome); });
}

int runReviewCommand(const Arguments& args) {
  ReviewRequest request;
  request.modelPath = args.text("model");
  request.registration.packPath = args.text("pack");
  request.registration.sessionFolder = args.text("session");
  request.registration.workspace = args.text("workspace");
  request.registration.near = args.text("near");
  if (args.isSet("pose-file")) request.manualPose = readPoseFile(args.text("pose-file"));
  readExpectedPose(args, request.registration.options);
  if (args.isSet("tolerance"))
    request.review.tolerances = tolerancePreset(args.text("tolerance").toStdString());
  if (args.isSet("bcf-out") && !args.isSet("bcf-in"))
    throw UsageError("--bcf-out writes the update of a --bcf-in archive; give --bcf-in too");
  if (args.isSet("bcf-in") && !args.isSet("bcf-out") && !args.isSet("bcf") && !args.isSet("bcf3"))
    throw UsageError(
        "--bcf-in needs somewhere to write the update: --bcf-out F (its own version), --bcf F "
        "(2.1) or --bcf3 F (3.0); the coordinator's file is never written over");
  if (args.isSet("walk")) return runReviewWalkCommand(args, request);
  const Progress progress = consoleProgress(args.isSet("quiet"));
  const ReviewOutcome outcome = runReview(request, progress);
  writeReports(args, request, outcome, progress);
  QJsonObject summary = outcome.summary;
  if (args.isSet("bcf-in"))
    summary.insert(QStringLiteral("bcfUpdate"), updateCoordinatorArchives(args, request, outcome));
  return printOutcome(args, summary, [&] { printFindings(outcome); });
}

}  // namespace

Command reviewCommand() {
  CommandSpec spec{
      "review",
      "Register a session and compare it with the model, element by element.",
      {},
      std::vector<OptionSpec>{
          modelOption("The building model."), packOption(), sessionOption(), workspaceOption(),
          nearOption(),
          path({"pose-file"}, "FILE",
               "Review in this pose instead of the engine's: JSON with \"T_bim_from_world\", 16 "
               "numbers, row-major (as results and truth.json write it).")} +
          expectedPoseOptions() +
          std::vector<OptionSpec>{
              text({"tolerance"}, "PRESET",
                   "Tolerance preset: din18202 (default), din18202-finished, din18202-high, or a "
                   "JSON "
                   "preset file."),
              path({"pdf"}, "F", "Write the PDF report to F."),
              path({"csv"}, "F", "Write one row per observed element to F."),
              path(
                  {"bcf"}, "F",
                  "Write the findings as BCF 2.1 to F; with --bcf-in, the updated archive as 2.1."),
              path(
                  {"bcf3"}, "F",
                  "Write the findings as BCF 3.0 to F; with --bcf-in, the updated archive as 3.0."),
              flag(
                  {"bcf3-colour"},
                  "Also colour the elements in BCF 3.0 viewpoints, as the 3.0 schema writes it. By "
                  "default they are selected only: @thatopen/components and bcf-js cannot read 3.0 "
                  "colours."),
              path(
                  {"bcf-in"}, "F",
                  "A coordinator's BCF archive (2.1 or 3.0, as a tracker edited it), or a folder "
                  "of "
                  "them (merged: a topic in several keeps its latest copy and all their comments), "
                  "to bring up to date: comments on the findings still there and on the elements "
                  "now within tolerance (labelled verified), new topics for new findings."),
              path({"bcf-out"}, "F",
                   "Where the updated --bcf-in archive goes, in its own BCF version (3.0 when a "
                   "folder mixes both)."),
              flag(
                  {"close-verified"},
                  "Also close the verified topics, with the closed status the archive's extensions "
                  "name."),
              path({"ply"}, "F",
                   "Write the deviation points to F (PLY, float property 'deviation' in metres)."),
              text({"author"}, "EMAIL",
                   "E-mail address the BCF topics are created by (default: $PLUMB_AUTHOR, else "
                   "user@host)."),
              text({"site"}, "NAME", "Site name on the reports (default: the model's file name)."),
              flag({"walk"},
                   "The session is a walk through many rooms: register it along the way (as "
                   "register --walk), review each frame in its own pose, and name the rooms each "
                   "element was seen from; with a simulator's truth, compare the verdicts with a "
                   "review from the true poses."),
              flag({"no-refine"},
                   "With --walk: review each frame in the walk registration's pose, without "
                   "refining the poses along the walk first."),
              jsonFlag(), quietFlag()}};
  return {spec, runReviewCommand};
}

}  // namespace plumb::cli
