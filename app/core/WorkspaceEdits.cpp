#include "core/WorkspaceEdits.h"

#include <functional>
#include <limits>

#include "desktop/prep/SitePreparer.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

void requireIndex(int index, int count, const char* what) {
  if (index < 0 || index >= count)
    throw Error(ErrorCode::InvalidArgument, {},
                std::string("there is no workspace ") + std::to_string(index + 1) + " to " + what +
                    " (the pack has " + std::to_string(count) + ")");
}

/// Throws unless `step` names workspaces among `count` (two different ones for a merge).
void requireStep(const WorkspaceRegrouping& step, int count) {
  const bool merge = step.kind == WorkspaceRegrouping::Kind::Merge;
  requireIndex(step.first, count, merge ? "merge" : "split");
  if (!merge) return;
  requireIndex(step.second, count, "merge");
  if (step.second == step.first)
    throw Error(ErrorCode::InvalidArgument, {}, "a workspace cannot be merged with itself");
}

}  // namespace

WorkspaceEdits withRegrouping(const WorkspaceEdits& edits, const WorkspaceRegrouping& step,
                              int count) {
  requireStep(step, count);
  WorkspaceEdits out;
  out.regroupings = edits.regroupings;
  out.regroupings.push_back(step);
  // Where the workspace at `index` goes (-1: it is gone or renamed by the step).
  std::function<int(int)> moved;
  if (step.kind == WorkspaceRegrouping::Kind::Merge) {
    moved = [&](int index) {
      if (index == step.second) return -1;
      return index > step.second ? index - 1 : index;
    };
  } else {
    moved = [&](int index) {
      if (index == step.first) return -1;
      return index > step.first ? index + 1 : index;
    };
  }
  for (const auto& [index, name] : edits.names) {
    const int to = moved(index);
    if (to >= 0) out.names[to] = name;
  }
  for (int index : edits.excluded) {
    const bool merged = step.kind == WorkspaceRegrouping::Kind::Merge && index == step.first;
    const int to = moved(index);
    if (to >= 0 && !merged) out.excluded.insert(to);
  }
  return out;
}

Pack regroupWorkspaces(const Pack& pack, const std::vector<WorkspaceRegrouping>& steps,
                       SitePreparer& preparer, const Progress& progress) {
  const Model& model = preparer.model();
  if (!steps.empty() && (model.origin - pack.origin).norm() > 1e-6)
    throw Error(ErrorCode::InvalidArgument, model.path,
                "the pack was prepared from another model (its origin differs), so its "
                "workspaces cannot be rebuilt from this one");
  if (!steps.empty() && !pack.sourceSha256.empty() && !model.sha256.empty() &&
      pack.sourceSha256 != model.sha256)
    throw Error(ErrorCode::InvalidArgument, model.path,
                "the pack was prepared from another version of the model (SHA-256 " +
                    pack.sourceSha256.substr(0, 12) + " there, " + model.sha256.substr(0, 12) +
                    " here): open the model it was made from, or build the pack again");
  Pack out = pack;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const WorkspaceRegrouping& step = steps[s];
    const int count = int(out.workspaces.size());
    Progress within = progress;
    if (progress.report)
      within.report = [&, s](const std::string& stage, double f) {
        progress.report(stage, (double(s) + f) / double(steps.size()));
      };
    requireStep(step, count);
    if (step.kind == WorkspaceRegrouping::Kind::Merge) {
      std::vector<Vec3f> probes = out.workspaces[std::size_t(step.first)].probes;
      const std::vector<Vec3f>& more = out.workspaces[std::size_t(step.second)].probes;
      probes.insert(probes.end(), more.begin(), more.end());
      out.workspaces[std::size_t(step.first)] =
          preparer.buildWorkspace(probes, pack.parameters, std::size_t(step.first), within);
      out.workspaces.erase(out.workspaces.begin() + step.second);
      for (PackMarker& m : out.markers) {
        if (m.workspace == step.second) m.workspace = step.first;
        if (m.workspace > step.second) --m.workspace;
      }
    } else {
      const auto parts = preparer.splitProbes(out.workspaces[std::size_t(step.first)].probes,
                                              pack.parameters, within);
      PackWorkspace second =
          preparer.buildWorkspace(parts[1], pack.parameters, std::size_t(step.first + 1), within);
      out.workspaces[std::size_t(step.first)] =
          preparer.buildWorkspace(parts[0], pack.parameters, std::size_t(step.first), within);
      out.workspaces.insert(out.workspaces.begin() + step.first + 1, std::move(second));
      for (PackMarker& m : out.markers) {
        if (m.workspace > step.first) {
          ++m.workspace;
        } else if (m.workspace == step.first) {
          // The half with the probe nearest the code.
          const Vec3f at = (m.centreBim() - out.origin).cast<float>();
          const auto nearest = [&](const std::vector<Vec3f>& probes) {
            float best = std::numeric_limits<float>::infinity();
            for (const Vec3f& p : probes) best = std::min(best, (p - at).squaredNorm());
            return best;
          };
          if (nearest(parts[1]) < nearest(parts[0])) m.workspace = step.first + 1;
        }
      }
    }
  }
  return out;
}

Pack renameAndExclude(const Pack& pack, const WorkspaceEdits& edits) {
  const int count = int(pack.workspaces.size());
  for (const auto& [index, name] : edits.names) {
    requireIndex(index, count, "rename");
    if (name.empty())
      throw Error(ErrorCode::InvalidArgument, {},
                  "workspace " + std::to_string(index + 1) + " cannot have an empty name");
  }
  for (int index : edits.excluded) requireIndex(index, count, "leave out");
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
  // Markers keep their rooms, renumbered; a marker in a room left out is in none.
  for (PackMarker& m : out.markers) {
    if (m.workspace < 0 || m.workspace >= count) continue;
    if (edits.excluded.count(m.workspace)) {
      m.workspace = -1;
      continue;
    }
    int before = 0;
    for (int w : edits.excluded) before += w < m.workspace ? 1 : 0;
    m.workspace -= before;
  }
  return out;
}

Pack applyWorkspaceEdits(const Pack& pack, const WorkspaceEdits& edits, SitePreparer* preparer,
                         const Progress& progress) {
  if (edits.regroupings.empty()) return renameAndExclude(pack, edits);
  if (!preparer)
    throw Error(ErrorCode::InvalidArgument, {},
                "merging or splitting workspaces needs the model the pack was prepared from");
  return renameAndExclude(regroupWorkspaces(pack, edits.regroupings, *preparer, progress), edits);
}

}  // namespace plumb
