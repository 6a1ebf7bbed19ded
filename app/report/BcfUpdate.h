#pragma once
// BCF both ways: a coordinator's archive, as a tracker edited it (statuses, comments,
// assignees, new viewpoints; 2.1 or 3.0), brought up to date with a later review of the site.
// Every topic keeps what the tracker wrote; the review adds comments, which are the history:
// - a finding still there gets the new figures;
// - an element of a topic that is now within tolerance gets "verified within tolerance" and
//   the label "verified", and its status changes only when asked (closeVerified), to the closed
//   status the project's extensions name. The coordinator decides.
// - one that the review could not judge (uncertain) gets "could not confirm" and its figures;
// - a new finding gets a new topic.
// Topics are matched by their GUIDs, which Plumb derives from the finding (findingKey); an
// unexpected object whose GUID is new (its centre fell in another 0.5 m cell) is matched to
// Plumb's earlier topic on an object centred within 0.5 m of it. Only Plumb's own topics
// (labelled Plumb) are verified, by the element they select.

#include <string>

#include "report/Bcf.h"
#include "report/ReviewReport.h"

namespace plumb {

struct BcfUpdateOptions {
  std::string date;         ///< Of the review, ISO 8601 UTC.
  std::string sessionName;  ///< The session reviewed, as the comments name it.
  bool closeVerified = false;
};

struct BcfUpdateSummary {
  int verified = 0;          ///< Topics whose element is now within tolerance.
  int stillOut = 0;          ///< Findings still there (out of tolerance or missing).
  int added = 0;             ///< New topics.
  int matchedByPlace = 0;    ///< Of the stillOut, unexpected objects found by their place.
  int closed = 0;            ///< Of the verified, closed (closeVerified).
  std::string closedStatus;  ///< The status they were closed with; empty when none.
  std::string note;          ///< Why verified topics were left open, when they were.
};

/// The closed status the archive's extensions name (CLOSED, Closed, Resolved, ...); for a 2.1
/// archive without an extension schema, "Closed". Empty when the extensions name none.
std::string closedStatusOf(const BcfArchive& archive);

/// Brings `archive` (as readBcf read it) up to date with `review`.
BcfUpdateSummary updateBcf(BcfArchive& archive, const ReviewOutcome& review,
                           const ReviewReportOptions& report, const BcfUpdateOptions& options);

}  // namespace plumb
