#pragma once
// What a coordinator changes in a prepared pack's workspaces before pushing it: names (the
// room as people call it) and workspaces left out (a shaft, a space nobody will stand in).
// Applying them needs no recomputation: each workspace's shells and features are its own.

#include <map>
#include <set>
#include <string>

#include "headset/pack/Pack.h"

namespace plumb {

struct WorkspaceEdits {
  std::map<int, std::string> names;  ///< By workspace index in the prepared pack.
  std::set<int> excluded;
  bool empty() const { return names.empty() && excluded.empty(); }
};

/// `pack` with the edits applied: renamed workspaces, excluded ones removed (the others keep
/// their order). Throws Error(InvalidArgument) when every workspace would be excluded or an
/// index is out of range.
Pack applyWorkspaceEdits(const Pack& pack, const WorkspaceEdits& edits);

}  // namespace plumb
