#pragma once
// Plumb Studio's work on the pack's workspaces: the live preview of the preparation's layout,
// the workspace list and its edits (rename, leave out, merge, split) and the QR markers placed,
// all through the undo stack; the inner-shell preview; writing the edited pack and the marker
// sheet. The work is app/core's (WorkspaceEdits, PackMarkers) and the engine's (SitePreparer),
// on a worker thread.

#include <QObject>
#include <memory>

#include "core/WorkspaceEdits.h"
#include "headset/geometry/PointCloud.h"
#include "studio/StudioParts.h"

namespace plumb {
struct Pack;
}

namespace plumb::studio {

class WorkspaceWork : public QObject {
  Q_OBJECT
 public:
  /// Connects the Pack dock's requests (all but building a pack, which is the window's).
  explicit WorkspaceWork(const StudioParts& parts);

  /// The pack built or opened: its workspaces listed, not edited yet.
  void setPack(std::shared_ptr<const Pack> pack);
  /// Lists the workspaces as edited, with the markers in the view.
  void showWorkspaces();
  /// Shows the cells, probes, sight lines and workspaces of the Pack dock's parameters (a
  /// background task recomputing only the stages whose parameters changed).
  void previewWorkspaces();
  /// Merges or splits workspaces of the current pack (a background task rebuilding only the
  /// workspaces it changes), through the undo stack.
  void regroupWorkspaces(const WorkspaceRegrouping& step);
  /// Replays a project's edits on the pack just opened.
  void applyProjectEdits(const WorkspaceEdits& edits);
  /// Rewrites the current pack with the workspace edits (a background task).
  void writeEditedPack();
  /// A QR marker of `sizeM` on `element` near `pointMesh` (mesh frame), added to the pack's
  /// markers through the undo stack; a place where it cannot go gets a dialog saying why.
  void placeMarkerAt(int element, const Vec3d& pointMesh, double sizeM);
  /// The marker sheet (PDF) of the pack as edited (a background task).
  void exportMarkerSheet(const QString& path);

 signals:
  /// The workspaces or markers shown changed (the window's actions depend on them).
  void workspacesChanged();

 private:
  void showMarkers();
  bool markersEdited() const;
  void showShell(int workspace);
  /// Changes the names and exclusions through the undo stack.
  void editWorkspaces(const QString& text, const WorkspaceEdits& edits);
  void pushWorkspaceEdit(const QString& text, const WorkspaceEdits& edits,
                         std::shared_ptr<const Pack> regrouped);

  StudioParts parts_;
};

}  // namespace plumb::studio
