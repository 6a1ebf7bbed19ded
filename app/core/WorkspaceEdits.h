#pragma once
// What a coordinator changes in a prepared pack's workspaces before pushing it:
// - regroupings, in order: two workspaces merged into one (a room cut in two by the
//   clustering), or one split in two (two rooms it joined). Only the workspaces they change are
//   rebuilt, from the model, reusing the shell rays already cast (SitePreparer);
// - names (the room as people call it) and workspaces left out (a shaft, a space nobody will
//   stand in), by index after the regroupings. These need no recomputation.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "headset/common/Progress.h"
#include "headset/pack/Pack.h"

namespace plumb {

class SitePreparer;

struct WorkspaceRegrouping {
  enum class Kind { Merge, Split };
  Kind kind = Kind::Merge;
  int first = 0;   ///< Workspace index before this step (merge: the one that stays).
  int second = 0;  ///< Merge only: the workspace merged into `first`.
  bool operator==(const WorkspaceRegrouping& o) const {
    return kind == o.kind && first == o.first && second == o.second;
  }
};

struct WorkspaceEdits {
  std::vector<WorkspaceRegrouping> regroupings;
  std::map<int, std::string> names;  ///< By workspace index after the regroupings.
  std::set<int> excluded;
  bool empty() const { return regroupings.empty() && names.empty() && excluded.empty(); }
};

/// `edits` with `step` appended, names and exclusions moved to the indices after it: a merged
/// workspace keeps the first one's name and is included; the halves of a split one take
/// names from their IfcSpaces; the workspaces after them shift. Throws
/// Error(InvalidArgument) for an index out of range among `count` workspaces, or a merge of
/// a workspace with itself.
WorkspaceEdits withRegrouping(const WorkspaceEdits& edits, const WorkspaceRegrouping& step,
                              int count);

/// `pack` with `steps` applied in order. Each merged or split workspace is rebuilt by
/// `preparer`, whose model must be the pack's (Error(InvalidArgument) naming the model
/// otherwise); the others are kept as they are.
Pack regroupWorkspaces(const Pack& pack, const std::vector<WorkspaceRegrouping>& steps,
                       SitePreparer& preparer, const Progress& progress = {});

/// `pack` with the names and exclusions of `edits` applied: renamed workspaces, excluded ones
/// removed (the others keep their order). The regroupings must have been applied to `pack`
/// already (regroupWorkspaces). Throws Error(InvalidArgument) when every workspace would be
/// excluded or an index is out of range.
Pack renameAndExclude(const Pack& pack, const WorkspaceEdits& edits);

/// Every edit: regroupWorkspaces (when there are regroupings; `preparer` is then required),
/// then renameAndExclude.
Pack applyWorkspaceEdits(const Pack& pack, const WorkspaceEdits& edits,
                         SitePreparer* preparer = nullptr, const Progress& progress = {});

}  // namespace plumb
