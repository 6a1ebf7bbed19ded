#include "core/WorkspaceEdits.h"

#include "headset/common/Error.h"

namespace plumb {

Pack applyWorkspaceEdits(const Pack& pack, const WorkspaceEdits& edits) {
  const int count = int(pack.workspaces.size());
  for (const auto& [index, name] : edits.names)
    if (index < 0 || index >= count || name.empty())
      throw Error(ErrorCode::InvalidArgument, {},
                  "cannot rename workspace " + std::to_string(index) + " to '" + name + "'");
  for (int index : edits.excluded)
    if (index < 0 || index >= count)
      throw Error(ErrorCode::InvalidArgument, {},
                  "there is no workspace " + std::to_string(index) + " to leave out");
  if (int(edits.excluded.size()) >= count)
    throw Error(ErrorCode::InvalidArgument, {}, "a pack needs at least one workspace");
  Pack out = pack;
  out.workspaces.clear();
  for (int w = 0; w < count; ++w) {
    if (edits.excluded.count(w)) continue;
    PackWorkspace workspace = pack.workspaces[std::size_t(w)];
    const auto renamed = edits.names.find(w);
    if (renamed != edits.names.end()) workspace.name = renamed->second;
    out.workspaces.push_back(std::move(workspace));
  }
  return out;
}

}  // namespace plumb
