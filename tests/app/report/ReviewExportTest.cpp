// The one review export: the format a file's name asks for, and one default author for the
// command line, the demo and Plumb Studio.

#include <gtest/gtest.h>

#include <cstdlib>

#include "report/ReviewExport.h"

namespace plumb {
namespace {

TEST(ReviewExport, TheFileEndingChoosesTheFormatWhateverItsCase) {
  EXPECT_EQ(reviewFormatOf(QStringLiteral("a/review.pdf")), ReviewFormat::Pdf);
  EXPECT_EQ(reviewFormatOf(QStringLiteral("elements.CSV")), ReviewFormat::Csv);
  EXPECT_EQ(reviewFormatOf(QStringLiteral("findings.bcf")), ReviewFormat::Bcf21);
  EXPECT_EQ(reviewFormatOf(QStringLiteral("findings.bcfzip")), ReviewFormat::Bcf30);
  EXPECT_EQ(reviewFormatOf(QStringLiteral("points.ply")), ReviewFormat::Ply);
  EXPECT_FALSE(reviewFormatOf(QStringLiteral("notes.txt")).has_value());
  EXPECT_FALSE(reviewFormatOf(QStringLiteral("no-ending")).has_value());
}

TEST(ReviewExport, TheDefaultAuthorIsTheEnvironmentsOrTheUserAtTheHost) {
  ::setenv("PLUMB_AUTHOR", "site.lead@example.com", 1);
  EXPECT_EQ(defaultReportAuthor(), "site.lead@example.com");
  ReviewReportOptions unnamed;
  EXPECT_EQ(withDefaults(unnamed).author, "site.lead@example.com");
  ReviewReportOptions named;
  named.author = "bim@example.com";
  EXPECT_EQ(withDefaults(named).author, "bim@example.com");  // a named author is kept
  ::unsetenv("PLUMB_AUTHOR");
  ::setenv("USER", "coordinator", 1);
  const std::string fallback = defaultReportAuthor();
  EXPECT_EQ(fallback.rfind("coordinator@", 0), 0u) << fallback;
  EXPECT_EQ(fallback.substr(fallback.size() - 6), ".local") << fallback;
}

}  // namespace
}  // namespace plumb
