#pragma once
// Plumb Studio's main window: the 3D view in the middle; the model tree, the pack builder, the
// devices and the review in docks; menus, shortcuts and a status bar. It makes the parts and
// wires them together. What is open lives in SiteDocument; the work on it in WorkspaceWork,
// ReviewWork and DeviceWork, each task on a worker thread (TaskRunner) through the same app/core
// and report functions as the command line, with progress and Cancel. The window itself opens
// models, packs, projects and the demo, and builds packs.

#include <QMainWindow>
#include <array>
#include <memory>
#include <optional>

#include "studio/Dialogs.h"
#include "studio/StudioParts.h"
#include "studio/document/SiteDocument.h"

class QAction;
class QDoubleSpinBox;
class QProgressBar;
class QToolBar;

namespace plumb::studio {

class DeviceWork;
class ReviewWork;
class WorkspaceWork;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(std::unique_ptr<Dialogs> dialogs, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Each starts a background task; `taskFinished` tells when it is done.
  void openModel(const QString& path);
  void openPack(const QString& path);
  void buildPack(const QString& packPath);
  /// The project file (.plumbsite): model, parameters, pack, devices, sessions reviewed.
  void saveProject(const QString& path);
  void openProject(const QString& path);
  /// Opens `folder` as written by `plumb demo` (site/model.glb, site.plumbpack, session/).
  void openDemo(const QString& folder);
  bool busy() const;
  /// The About box's text: the version and the libraries' versions.
  QString aboutText() const;
  /// The box (mesh frame) around the selected element, or else the selected workspace, with
  /// a margin; nothing when neither is selected.
  std::optional<std::array<double, 6>> selectionBox() const;

  /// The window's parts: what is open, the views and panels, and the work done on them.
  const StudioParts& parts() const { return parts_; }
  SiteDocument* document() const { return parts_.document; }
  SceneView* sceneView() const { return parts_.scene; }
  ModelTreePanel* modelTree() const { return parts_.tree; }
  PackPanel* packPanel() const { return parts_.pack; }
  ReviewPanel* reviewPanel() const { return parts_.review; }
  DevicesPanel* devicesPanel() const { return parts_.devices; }
  QUndoStack* undoStack() const { return parts_.undo; }
  WorkspaceWork* workspaces() const { return workspaces_; }
  ReviewWork* reviews() const { return reviews_; }
  DeviceWork* devices() const { return devices_; }
  QAction* sectionAction() const { return section_; }
  QAction* sectionBoxAction() const { return sectionBox_; }
  QAction* placeMarkerAction() const { return placeMarker_; }

 signals:
  /// `error` is empty on success, "cancelled" when the user stopped it.
  void taskFinished(const QString& what, const QString& error);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createDocks();
  void connectParts();
  void createActions();  ///< The menus and the toolbar, each made by one of these:
  void createFileMenu();
  void createEditMenu();
  QToolBar* createViewMenu();  ///< With the toolbar's view tools.
  QMenu* createToolsMenu(QToolBar* toolbar);
  void createLanguageMenu(QMenu* tools);
  void updateActions();
  void selectElement(int element);
  void about();
  void rememberRecent(const QString& path);
  void updateRecentMenu();
  /// Opens what the document says comes next (a project's or the demo's pack, the demo's
  /// session), once the events of the task just done are handled.
  void openNext(const SiteDocument::NextStep& next);

  std::unique_ptr<Dialogs> dialogs_;
  StudioParts parts_;
  QProgressBar* progress_;
  WorkspaceWork* workspaces_ = nullptr;
  ReviewWork* reviews_ = nullptr;
  DeviceWork* devices_ = nullptr;
  QAction *section_ = nullptr, *sectionBox_ = nullptr;
  QAction *placeMarker_ = nullptr, *markerSheet_ = nullptr;
  QDoubleSpinBox* markerSize_ = nullptr;
  QDoubleSpinBox* sectionHeight_ = nullptr;
  QAction *openModel_, *openPack_, *openSession_, *buildPack_, *exportReport_, *updateTopics_,
      *cancel_;
  QMenu* recent_ = nullptr;
};

}  // namespace plumb::studio
