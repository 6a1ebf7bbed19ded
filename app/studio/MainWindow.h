#pragma once
// Plumb Studio's main window: the 3D view in the middle; the model tree, the pack builder and
// the review in docks; menus, shortcuts and a status bar. Every long task (opening a model,
// building a pack, reviewing a session, exporting) runs on a worker thread through the same
// app/core and report functions as the command line, with progress and Cancel.

#include <QMainWindow>
#include <memory>

#include "core/PrepareJob.h"
#include "core/ReviewJob.h"
#include "studio/Dialogs.h"

class QAction;
class QLabel;
class QProgressBar;

namespace plumb::studio {

class BackgroundTask;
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
  void openSession(const QString& folder);
  void exportReport(const QString& path);  ///< By extension: .pdf, .csv, .bcf, .bcfzip, .ply
  /// Opens `folder` as written by `plumb demo` (site/model.glb, site.plumbpack, session/).
  void openDemo(const QString& folder);
  bool busy() const;

  SceneView* sceneView() const { return scene_; }
  ModelTreePanel* modelTree() const { return tree_; }
  PackPanel* packPanel() const { return pack_; }
  ReviewPanel* reviewPanel() const { return review_; }
  QString packPath() const { return packPath_; }

 signals:
  /// `error` is empty on success.
  void taskFinished(const QString& what, const QString& error);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createActions();
  void runTask(const QString& what, std::function<void(const Progress&)> work,
               std::function<void()> done);
  void updateActions();
  void selectElement(int element);
  void about();

  std::unique_ptr<Dialogs> dialogs_;
  SceneView* scene_;
  ModelTreePanel* tree_;
  PackPanel* pack_;
  ReviewPanel* review_;
  QLabel* status_;
  QProgressBar* progress_;
  BackgroundTask* task_ = nullptr;
  QString taskName_;
  QAction *openModel_, *openPack_, *openSession_, *buildPack_, *exportReport_, *cancel_;

  QString modelPath_, packPath_, sessionFolder_;
  std::shared_ptr<const Model> model_;
  std::shared_ptr<const ReviewOutcome> reviewed_;
  QString pendingSession_;  ///< Opened once the demo's model is in.
};

}  // namespace plumb::studio
