#pragma once
// A BCF archive brought from one version to the other (2.1 <-> 3.0), document by document, in
// the form and order the target version's XSDs ask for, so that a coordinator's archive can be
// given back in the version their tracker reads:
// - markups: lists wrapped (3.0) or repeated (2.1), comments and viewpoints moved between Markup
//   and Topic, header files, document references (3.0's documents.xml and documents/ folder);
// - viewpoints: view setup hints, colours (3.0 writes them only with SchemaColour, as
//   writeBcf does), bitmaps, AspectRatio (3.0 asks for it: the snapshot's, else 4:3);
// - project, version, and the extensions (every value a topic uses is listed);
// - GUIDs lower case, as 3.0 asks.
// What cannot be carried as it was is said in the notes, one line per kind of loss.

#include <string>
#include <vector>

#include "report/Bcf.h"

namespace plumb {

/// 3.x archives are 3.0; every other one is read as 2.1.
BcfVersion bcfVersionOf(const BcfArchive& archive);

struct BcfConversion {
  BcfArchive archive;
  std::vector<std::string> notes;  ///< What was changed or left out on the way, and why.
};

/// `archive` (as readBcf read it) in `version`; the same archive when it is in it already.
BcfConversion convertBcf(const BcfArchive& archive, BcfVersion version,
                         Bcf3Colouring colouring = Bcf3Colouring::SelectionOnly);

}  // namespace plumb
