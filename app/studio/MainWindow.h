#pragma once
// Plumb Studio's main window: the 3D view in the middle; the model tree, the pack builder and
// the review in docks; menus, shortcuts and a status bar. Every long task (opening a model,
// building a pack, reviewing a session, exporting) runs on a worker thread through the same
// app/core and report functions as the command line, with progress and Cancel.

#include <QMainWindow>
#include <memory>

#include "device/DeviceLink.h"

#include "core/AlignmentFeedback.h"
#include "core/PrepareJob.h"
#include "core/ReviewJob.h"
#include "core/SessionTimeline.h"
#include "core/WorkspaceEdits.h"
#include "studio/Dialogs.h"
#include "studio/document/SiteDocument.h"

class QAction;
class QDoubleSpinBox;
class QUndoStack;
class QLabel;
class QProgressBar;
class QToolBar;

namespace plumb {
class SitePreparer;
}

namespace plumb::studio {

class BackgroundTask;
class DevicesPanel;
class ModelTreePanel;
class PackPanel;
class ReviewPanel;
class SceneView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(std::unique_ptr<Dialogs> dialogs, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Each starts a background task; `taskFinished` tells when it is done.
  void openModel(const QString& path);
  void openPack(const QString& path);
  void buildPack(const QString& packPath);
  /// With `manualPose`: the review uses that T_bim_from_world (manual alignment) and records it
  /// in the session's log.
  /// With `room`: aligned by hand from scratch in that pack workspace (ReviewRequest::manualRoom).
  void openSession(const QString& folder,
                   const std::optional<Eigen::Matrix4d>& manualPose = std::nullopt,
                   std::optional<int> room = std::nullopt);
  /// Manual alignment from scratch: the last session opened (even one that did not register),
  /// set level in room `room` of the pack, ready to nudge with live feedback.
  void alignInRoom(int room);
  /// The review's pose (SiteDocument::reviewPose) moved by the review panel's nudge.
  Eigen::Matrix4d nudgedReviewPose() const;
  /// Fitness and RMSE of the reviewed scan at nudgedReviewPose(); nothing without a review.
  std::optional<Fitness> liveAlignment() const;
  void exportReport(const QString& path);  ///< By extension: .pdf, .csv, .bcf, .bcfzip, .ply
  /// The project file (.plumbsite): model, parameters, pack, devices, sessions reviewed.
  void saveProject(const QString& path);
  void openProject(const QString& path);
  /// Opens `folder` as written by `plumb demo` (site/model.glb, site.plumbpack, session/).
  void openDemo(const QString& folder);
  bool busy() const;
  /// The About box's text: the version and the libraries' versions.
  QString aboutText() const;

  /// The Devices dock's work: add a headset (asks its details, password, trust), list its
  /// sessions, push the current pack, pull a session into `folder`/SESSION, delete one.
  void addDevice();
  void refreshSessions();
  void pushToDevice();
  void pullFromDevice(const QString& session, const QString& intoFolder);
  void deleteFromDevice(const QString& session);
  DevicesPanel* devicesPanel() const { return devices_; }

  /// What is open: files, sessions, what a project opens next.
  SiteDocument* document() const { return document_; }
  SceneView* sceneView() const { return scene_; }
  ModelTreePanel* modelTree() const { return tree_; }
  PackPanel* packPanel() const { return pack_; }
  ReviewPanel* reviewPanel() const { return review_; }
  QAction* sectionAction() const { return section_; }
  QAction* sectionBoxAction() const { return sectionBox_; }
  /// The box (mesh frame) around the selected element, or else the selected workspace, with
  /// a margin; nothing when neither is selected.
  std::optional<std::array<double, 6>> selectionBox() const;
  QUndoStack* undoStack() const { return undo_; }
  /// Rewrites the current pack with the workspace edits (a background task).
  void writeEditedPack();
  /// Shows the cells, probes, sight lines and workspaces of the parameters in the pack panel
  /// (a background task recomputing only the stages whose parameters changed).
  void previewWorkspaces();
  /// Merges or splits workspaces of the current pack (a background task rebuilding only the
  /// workspaces it changes), through the undo stack.
  void regroupWorkspaces(const WorkspaceRegrouping& step);
  /// A QR marker on `element` near `pointMesh` (mesh frame), of the toolbar's size, added to
  /// the pack's markers through the undo stack; a place where it cannot go gets a dialog.
  void placeMarkerAt(int element, const Vec3d& pointMesh);
  /// The marker sheet (PDF) of the pack as edited (a background task).
  void exportMarkerSheet(const QString& path);
  QAction* placeMarkerAction() const { return placeMarker_; }

 signals:
  /// `error` is empty on success.
  void taskFinished(const QString& what, const QString& error);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  /// What the panels ask for, connected to the work that does it.
  void connectPackPanel();
  void connectReviewPanel();
  void connectDevicesPanel();
  void createActions();  ///< The menus and the toolbar, each made by one of these:
  void createFileMenu();
  void createEditMenu();
  QToolBar* createViewMenu();  ///< With the toolbar's view tools.
  QMenu* createToolsMenu(QToolBar* toolbar);
  void createLanguageMenu(QMenu* tools);
  void runTask(const QString& what, std::function<void(const Progress&)> work,
               std::function<void()> done);
  void updateActions();
  void selectElement(int element);
  void about();
  /// The chosen device and its password (asked once per run); nothing when cancelled.
  std::optional<std::pair<device::DeviceProfile, QString>> deviceAndPassword();
  /// Runs `work` with a client of the chosen device on the worker thread.
  void runOnDevice(const QString& what,
                   std::function<void(device::PortalClient&, const Progress&)> work,
                   std::function<void()> done);
  void showDevices();
  /// The trust-on-first-use question, for a client on a worker thread.
  device::TrustPrompt trustPrompt();

  std::unique_ptr<Dialogs> dialogs_;
  SiteDocument* document_;
  SceneView* scene_;
  ModelTreePanel* tree_;
  PackPanel* pack_;
  ReviewPanel* review_;
  DevicesPanel* devices_;
  QLabel* status_;
  QProgressBar* progress_;
  BackgroundTask* task_ = nullptr;
  QString taskName_;
  QAction* section_ = nullptr;
  QAction* sectionBox_ = nullptr;
  QAction* placeMarker_ = nullptr;
  QAction* markerSheet_ = nullptr;
  QDoubleSpinBox* markerSize_ = nullptr;
  void showMarkers();
  bool markersEdited() const;
  QDoubleSpinBox* sectionHeight_ = nullptr;
  QAction *openModel_, *openPack_, *openSession_, *buildPack_, *exportReport_, *cancel_;

  void showAlignmentFeedback();
  void showFrame(int frame);
  /// Shows the document's review: heatmap, histogram, timeline, table, summary line.
  void showReview();
  QString reviewSummary() const;
  /// The pack built or opened, for the preview.
  void setPack(std::shared_ptr<const Pack> pack);
  void showWorkspaces();
  /// Changes the names and exclusions through the undo stack.
  void editWorkspaces(const QString& text, const WorkspaceEdits& edits);
  void pushWorkspaceEdit(const QString& text, const WorkspaceEdits& edits,
                         std::shared_ptr<const Pack> regrouped);
  /// Replays a project's edits on the pack just opened.
  void applyProjectEdits(const WorkspaceEdits& edits);
  static std::shared_ptr<SitePreparer> makePreparer(std::shared_ptr<const Model> model);
  QUndoStack* undo_ = nullptr;
  void showShell(int workspace);
  QMenu* recent_ = nullptr;
  void rememberRecent(const QString& path);
  /// Opens what the document says comes next (a project's or the demo's pack, the demo's
  /// session), once the events of the task just done are handled.
  void openNext(const SiteDocument::NextStep& next);
  void updateRecentMenu();
};

}  // namespace plumb::studio
