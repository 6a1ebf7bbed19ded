#pragma once
// Several BCF archives of one site as one: the exports of more than one tracker, or copies that
// more than one person edited. Each is first brought to one version (report/BcfConvert.h).
// - A topic found in one archive is taken whole (its folder: markup, viewpoints, snapshots,
//   documents).
// - A topic found in several keeps the fields (status, title, assignee, ...) of the copy changed
//   last (its ModifiedDate, else its latest comment, else its CreationDate), and gains the
//   comments and viewpoints the other copies have and it has not (by their GUIDs), with their
//   files. Comments are then in date order: the topic's history.
// - Extensions list every value any archive allows; 3.0's documents.xml every document.

#include <string>
#include <vector>

#include "report/Bcf.h"

namespace plumb {

struct NamedBcfArchive {
  std::string name;  ///< As the notes call it (the file's name).
  BcfArchive archive;
};

struct BcfMergeResult {
  BcfArchive archive;
  std::vector<std::string> notes;  ///< Conversions, and archives of another project.
  int topicsInSeveral = 0;         ///< Topics that more than one archive held.
};

/// `archives` (at least one) as one archive in `version`; the project is the first archive's.
BcfMergeResult mergeBcf(const std::vector<NamedBcfArchive>& archives, BcfVersion version,
                        Bcf3Colouring colouring = Bcf3Colouring::SelectionOnly);

}  // namespace plumb
