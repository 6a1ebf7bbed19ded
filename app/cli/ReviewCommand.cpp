#include <QCommandLineParser>
#include <QJsonObject>
#include <QStringList>
#include <QSysInfo>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/ReviewJob.h"
#include "headset/common/AtomicFile.h"
#include "report/ReviewReport.h"

namespace plumb::cli {
namespace {

std::string defaultAuthor() {
  const QString fromEnvironment = qEnvironmentVariable("PLUMB_AUTHOR");
  if (!fromEnvironment.isEmpty()) return fromEnvironment.toStdString();
  QString user = qEnvironmentVariable("USER");
  if (user.isEmpty()) user = QStringLiteral("plumb");
  return (user + QLatin1Char('@') + QSysInfo::machineHostName() + QStringLiteral(".local"))
      .toStdString();
}

}  // namespace

int reviewCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  const QCommandLineOption model(QStringLiteral("model"), QStringLiteral("The building model."),
                                 QStringLiteral("MODEL"));
  const QCommandLineOption pack(QStringLiteral("pack"), QStringLiteral("Pack of the site."),
                                QStringLiteral("PACK"));
  const QCommandLineOption session(QStringLiteral("session"),
                                   QStringLiteral("StreamRecorder recording folder."),
                                   QStringLiteral("DIR"));
  const QCommandLineOption csv(QStringLiteral("csv"),
                               QStringLiteral("Write one row per observed element to F."),
                               QStringLiteral("F"));
  const QCommandLineOption ply(QStringLiteral("ply"),
                               QStringLiteral("Write the deviation points to F (PLY, float "
                                              "property 'deviation' in metres)."),
                               QStringLiteral("F"));
  const QCommandLineOption tolerance(
      QStringLiteral("tolerance"),
      QStringLiteral("Tolerance preset: din18202 (default), din18202-finished, din18202-high, or a "
                     "JSON preset file."),
      QStringLiteral("PRESET"));
  const QCommandLineOption pdf(QStringLiteral("pdf"), QStringLiteral("Write the PDF report to F."),
                               QStringLiteral("F"));
  const QCommandLineOption bcf(QStringLiteral("bcf"),
                               QStringLiteral("Write the findings as BCF 2.1 to F."),
                               QStringLiteral("F"));
  const QCommandLineOption bcf3(QStringLiteral("bcf3"),
                                QStringLiteral("Write the findings as BCF 3.0 to F."),
                                QStringLiteral("F"));
  const QCommandLineOption author(
      QStringLiteral("author"),
      QStringLiteral("E-mail address the BCF topics are created by (default: $PLUMB_AUTHOR, "
                     "else user@host)."),
      QStringLiteral("EMAIL"));
  const QCommandLineOption site(QStringLiteral("site"),
                                QStringLiteral("Site name on the reports (default: the model's "
                                               "file name)."),
                                QStringLiteral("NAME"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  parser.addOptions(
      {model, pack, session, tolerance, pdf, csv, bcf, bcf3, ply, author, site, json, quiet});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Register a session and compare it with the model, element "
                                     "by element."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    if (!parser.isSet(model) || !parser.isSet(pack) || !parser.isSet(session))
      throw Error(
          ErrorCode::InvalidArgument, {},
          "usage: plumb review --pack PACK --model MODEL --session DIR [--tolerance PRESET] "
          "[--pdf F] [--csv F] [--bcf F] [--bcf3 F] [--ply F] [--json]");
    ReviewRequest request;
    request.modelPath = parser.value(model);
    request.registration.packPath = parser.value(pack);
    request.registration.sessionFolder = parser.value(session);
    if (parser.isSet(ply)) request.plyPath = parser.value(ply);
    if (parser.isSet(tolerance))
      request.review.tolerances = tolerancePreset(parser.value(tolerance).toStdString());
    const Progress progress = consoleProgress(parser.isSet(quiet));
    const ReviewOutcome outcome = runReview(request, progress);
    if (parser.isSet(csv))
      writeFileAtomically(parser.value(csv).toStdString(),
                          elementReviewCsv(outcome.model, outcome.elements, request.review));
    ReviewReportOptions report;
    report.modelPath = request.modelPath.toStdString();
    report.sessionFolder = request.registration.sessionFolder.toStdString();
    report.siteName = parser.value(site).toStdString();
    report.author = parser.isSet(author) ? parser.value(author).toStdString() : defaultAuthor();
    if (parser.isSet(bcf)) {
      progress.update("writing BCF 2.1", 1.0);
      writeReviewBcf(parser.value(bcf).toStdString(), outcome, report, BcfVersion::V2_1);
    }
    if (parser.isSet(bcf3)) {
      progress.update("writing BCF 3.0", 1.0);
      writeReviewBcf(parser.value(bcf3).toStdString(), outcome, report, BcfVersion::V3_0);
    }
    if (parser.isSet(pdf)) {
      progress.update("writing PDF", 1.0);
      writeReviewPdf(parser.value(pdf).toStdString(), outcome, report);
    }
    if (parser.isSet(json)) {
      printJson(outcome.summary);
      return kExitOk;
    }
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
    return kExitOk;
  });
}

}  // namespace plumb::cli
