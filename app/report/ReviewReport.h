#pragma once
// The reports of a review (see core/ReviewJob.h): BCF issues for the design team's tools, and a
// PDF for people. Both render without a display.

#include <QImage>
#include <string>
#include <vector>

#include "core/ReviewJob.h"
#include "report/Bcf.h"

namespace plumb {

struct ReviewReportOptions {
  std::string author;    ///< E-mail address of whoever issues the report (BCF CreationAuthor).
  std::string siteName;  ///< Defaults to the model's file name.
  std::string modelPath;
  std::string sessionFolder;
  double colourRangeM = 0.05;  ///< Deviation colour scale: -range blue .. +range red.
  int snapshotWidth = 800, snapshotHeight = 600;
  double fieldOfViewDeg = 55;  ///< Vertical; inside BCF 2.1's 45 to 60.
  Bcf3Colouring bcf3Colouring = Bcf3Colouring::SelectionOnly;
};

/// What a report calls out: every element out of tolerance or missing, then every unexpected
/// cluster (linked to the element it stands against or on).
struct ReviewFinding {
  enum class Kind { Element, Unexpected } kind = Kind::Element;
  std::uint32_t element = 0;  ///< The element, or the one an unexpected cluster is linked to.
  std::size_t cluster = 0;    ///< Index into ReviewOutcome::unexpected.
  std::string title, description;
  Vec3d targetMesh = Vec3d::Zero();  ///< What the camera looks at, mesh frame.
};
std::vector<ReviewFinding> reviewFindings(const ReviewOutcome& review);

/// The camera of a finding's snapshot and BCF viewpoint, in the BIM frame: from where the
/// headset stood, toward the finding.
BcfCamera findingCamera(const ReviewOutcome& review, const ReviewFinding& finding,
                        const ReviewReportOptions& options);
QImage findingSnapshot(const ReviewOutcome& review, const ReviewFinding& finding,
                       const ReviewReportOptions& options);

/// The key a finding's topic GUID is made from, so that the same finding in a later session
/// keeps its topic: an element's by its GlobalId and its kind (out of tolerance, missing); an
/// unexpected cluster's by its place (its centre on a 0.5 m grid, BIM frame). Nothing of the
/// session (folder, date) is in it.
std::string findingKey(const ReviewOutcome& review, const ReviewFinding& finding);
/// The key of the project: the site (its name, else the model's file name, not its path).
std::string projectKey(const ReviewReportOptions& options);

std::vector<BcfTopic> reviewBcfTopics(const ReviewOutcome& review,
                                      const ReviewReportOptions& options);
void writeReviewBcf(const std::string& path, const ReviewOutcome& review,
                    const ReviewReportOptions& options, BcfVersion version);

/// Cover (site, model, session date, device, registration method, quality, uncertainty),
/// summary by status, plan heatmap with legend, deviation histogram, the element table, and a
/// page section per finding with its snapshot. Written to a temporary file, then renamed.
void writeReviewPdf(const std::string& path, const ReviewOutcome& review,
                    const ReviewReportOptions& options);

}  // namespace plumb
