#include "report/ReviewExport.h"

#include <QFileInfo>
#include <QSysInfo>

#include "headset/common/AtomicFile.h"

namespace plumb {

std::optional<ReviewFormat> reviewFormatOf(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("pdf")) return ReviewFormat::Pdf;
  if (suffix == QLatin1String("csv")) return ReviewFormat::Csv;
  if (suffix == QLatin1String("bcf")) return ReviewFormat::Bcf21;
  if (suffix == QLatin1String("bcfzip")) return ReviewFormat::Bcf30;
  if (suffix == QLatin1String("ply")) return ReviewFormat::Ply;
  return std::nullopt;
}

std::string defaultReportAuthor() {
  const QString fromEnvironment = qEnvironmentVariable("PLUMB_AUTHOR");
  if (!fromEnvironment.isEmpty()) return fromEnvironment.toStdString();
  QString user = qEnvironmentVariable("USER");
  if (user.isEmpty()) user = QStringLiteral("plumb");
  return (user + QLatin1Char('@') + QSysInfo::machineHostName() + QStringLiteral(".local"))
      .toStdString();
}

ReviewReportOptions withDefaults(ReviewReportOptions report) {
  if (report.author.empty()) report.author = defaultReportAuthor();
  return report;
}

namespace {

const char* formatName(ReviewFormat format) {
  switch (format) {
    case ReviewFormat::Pdf:
      return "PDF";
    case ReviewFormat::Csv:
      return "CSV";
    case ReviewFormat::Bcf21:
      return "BCF 2.1";
    case ReviewFormat::Bcf30:
      return "BCF 3.0";
    case ReviewFormat::Ply:
      return "PLY";
  }
  return "PDF";
}

void writeOne(const ReviewOutcome& review, const ReviewExport& out,
              const ReviewReportOptions& report) {
  switch (out.format) {
    case ReviewFormat::Pdf:
      writeReviewPdf(out.path, review, report);
      return;
    case ReviewFormat::Csv:
      writeFileAtomically(out.path, elementReviewCsv(review));
      return;
    case ReviewFormat::Bcf21:
      writeReviewBcf(out.path, review, report, BcfVersion::V2_1);
      return;
    case ReviewFormat::Bcf30:
      writeReviewBcf(out.path, review, report, BcfVersion::V3_0);
      return;
    case ReviewFormat::Ply:
      writeReviewPly(out.path, review, "Plumb deviation of session " + report.sessionFolder);
      return;
  }
}

}  // namespace

void exportReview(const ReviewOutcome& review, const std::vector<ReviewExport>& exports,
                  const ReviewReportOptions& report, const Progress& progress) {
  const ReviewReportOptions filled = withDefaults(report);
  for (std::size_t k = 0; k < exports.size(); ++k) {
    progress.update(std::string("writing ") + formatName(exports[k].format),
                    double(k) / double(exports.size()));
    writeOne(review, exports[k], filled);
  }
}

}  // namespace plumb
