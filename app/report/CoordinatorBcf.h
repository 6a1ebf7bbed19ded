#pragma once
// A coordinator's BCF brought up to date with a review, as `plumb review --bcf-in` and Studio's
// Review > Update Topics do it: read the archive (or every archive of a folder, merged), add the
// review's comments and topics (report/BcfUpdate.h), and write the result in the version(s)
// asked for, each a new file (the coordinator's are never written over).

#include <optional>
#include <string>
#include <vector>

#include "report/BcfUpdate.h"

namespace plumb {

/// The archives `path` names: itself, or every .bcf and .bcfzip file of the folder it is,
/// by name. Throws Error naming the path when there are none.
std::vector<std::string> bcfArchivesAt(const std::string& path);

struct CoordinatorBcfOutput {
  std::string path;
  std::optional<BcfVersion> version;  ///< None: the input's.
};

struct CoordinatorBcfRequest {
  std::string input;  ///< An archive, or a folder of them.
  std::vector<CoordinatorBcfOutput> outputs;
  BcfUpdateOptions update;
};

struct CoordinatorBcfResult {
  BcfUpdateSummary summary;
  std::vector<std::string> inputs;                           ///< The archives read.
  std::vector<std::pair<std::string, std::string>> written;  ///< Path, BCF version.
  int topicsInSeveral = 0;  ///< Topics more than one input archive held (merged).
  /// The update's own note (why verified topics stayed open), then versions, conversions and
  /// merges: what changed, and why.
  std::vector<std::string> notes;
};

/// Throws Error naming the file when an input cannot be read or an output written; an output
/// that is one of the inputs is refused.
CoordinatorBcfResult updateCoordinatorBcf(const CoordinatorBcfRequest& request,
                                          const ReviewOutcome& review,
                                          const ReviewReportOptions& report);

}  // namespace plumb
