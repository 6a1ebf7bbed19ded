#pragma once
// One way to export a review, for `plumb review`, `plumb demo` and Plumb Studio alike: the
// PDF, the element CSV, BCF 2.1 or 3.0, and the deviation PLY, each written atomically, with
// the same default author everywhere.

#include <QString>
#include <optional>
#include <string>
#include <vector>

#include "core/ReviewJob.h"
#include "headset/common/Progress.h"
#include "report/ReviewReport.h"

namespace plumb {

enum class ReviewFormat { Pdf, Csv, Bcf21, Bcf30, Ply };

/// The format a file name asks for: .pdf, .csv, .bcf (BCF 2.1), .bcfzip (BCF 3.0), .ply; none
/// for another ending.
std::optional<ReviewFormat> reviewFormatOf(const QString& path);

struct ReviewExport {
  ReviewFormat format = ReviewFormat::Pdf;
  std::string path;
};

/// Who issues a report when no one is named: $PLUMB_AUTHOR, otherwise user@host.local.
std::string defaultReportAuthor();

/// `report` with the fields a caller left empty filled in: the author (defaultReportAuthor).
ReviewReportOptions withDefaults(ReviewReportOptions report);

/// Writes every export of `review` (the CSV states the tolerances it was reviewed with),
/// reporting each on `progress`. Throws Error naming the file
/// that could not be written.
void exportReview(const ReviewOutcome& review, const std::vector<ReviewExport>& exports,
                  const ReviewReportOptions& report, const Progress& progress = {});

}  // namespace plumb
