#include "studio/MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSortFilterProxyModel>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>

#include "core/ErrorText.h"
#include "core/SessionTimeline.h"
#include "core/SiteProject.h"
#include "desktop/LibraryVersions.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/pack/PackWriter.h"
#include "device/DeviceError.h"
#include "headset/common/AtomicFile.h"
#include "headset/pack/PackReader.h"
#include "report/ReviewExport.h"
#include "report/ReviewPresentation.h"
#include "report/ReviewReport.h"
#include "studio/BackgroundTask.h"
#include "studio/DevicesPanel.h"
#include "studio/Language.h"
#include "studio/ModelTreePanel.h"
#include "studio/PackPanel.h"
#include "studio/ReviewPanel.h"
#include "studio/SceneView.h"
#include "studio/document/SiteDocument.h"

// Resources compiled into the static studio library are registered by hand.
static void initStudioResources() {
  Q_INIT_RESOURCE(plumb);
  Q_INIT_RESOURCE(translations);
}

namespace plumb::studio {
namespace {

// The box (xmin, xmax, ymin, ymax, zmin, zmax) holding 96% of the points along each axis: the
// room captured, without the few points seen through a door or a window.
std::optional<std::array<double, 6>> bulkBounds(const std::vector<Vec3f>& points) {
  if (points.empty()) return std::nullopt;
  std::array<double, 6> box{};
  std::vector<float> along(points.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < points.size(); ++i) along[i] = points[i][k];
    const auto at = [&](double share) {
      const auto nth = along.begin() + std::ptrdiff_t(share * double(along.size() - 1));
      std::nth_element(along.begin(), nth, along.end());
      return double(*nth);
    };
    box[2 * std::size_t(k)] = at(0.02);
    box[2 * std::size_t(k) + 1] = at(0.98);
  }
  return box;
}

}  // namespace

MainWindow::MainWindow(std::unique_ptr<Dialogs> dialogs, QWidget* parent)
    : QMainWindow(parent),
      dialogs_(std::move(dialogs)),
      document_(new SiteDocument(this)),
      scene_(new SceneView(this)),
      tree_(new ModelTreePanel(this)),
      pack_(new PackPanel(this)),
      review_(new ReviewPanel(this)),
      devices_(new DevicesPanel(this)),
      status_(new QLabel(tr("Open a model to start (File > Open Model)."), this)),
      progress_(new QProgressBar(this)) {
  initStudioResources();
  undo_ = new QUndoStack(this);
  setWindowTitle(tr("Plumb Studio"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/plumb.svg")));
  setCentralWidget(scene_);
  const auto dock = [this](QWidget* panel, const QString& title, const char* name,
                           Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(QString::fromLatin1(name));
    d->setWidget(panel);
    addDockWidget(area, d);
    return d;
  };
  QDockWidget* treeDock = dock(tree_, tr("Model"), "modelDock", Qt::LeftDockWidgetArea);
  QDockWidget* packDock = dock(pack_, tr("Pack"), "packDock", Qt::RightDockWidgetArea);
  QDockWidget* reviewDock = dock(review_, tr("Review"), "reviewDock", Qt::BottomDockWidgetArea);
  QDockWidget* devicesDock = dock(devices_, tr("Devices"), "devicesDock", Qt::RightDockWidgetArea);
  // The right docks run the window's full height: the Pack dock's parameters need it.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  tabifyDockWidget(packDock, devicesDock);
  packDock->raise();
  // Long texts must not resize anything (which would render the 3D view again).
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->hide();
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  createActions();
  auto* view = menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"));
  for (QDockWidget* d : {treeDock, packDock, devicesDock, reviewDock})
    view->addAction(d->toggleViewAction());

  connect(tree_, &ModelTreePanel::elementSelected, this, &MainWindow::selectElement);
  connect(tree_, &ModelTreePanel::visibilityChanged, scene_, &SceneView::setElementVisibility);
  connect(scene_, &SceneView::surfacePicked, this, &MainWindow::placeMarkerAt);
  connect(scene_, &SceneView::measured, this,
          [this](double metres) { status_->setText(tr("Distance: %1 m").arg(metres, 0, 'f', 3)); });
  connect(scene_, &SceneView::elementPicked, this, [this](int e) {
    tree_->selectElement(e);
    scene_->highlightElement(e);
  });
  connect(review_, &ReviewPanel::elementActivated, this, [this](int e) {
    tree_->selectElement(e);
    scene_->flyToElement(e);
  });
  connectPackPanel();
  connectReviewPanel();
  connectDevicesPanel();
  showDevices();
  connect(document_, &SiteDocument::filesChanged, this, &MainWindow::updateActions);
  connect(document_, &SiteDocument::projectPathChanged, this, [this](const QString& path) {
    rememberRecent(path);
    setWindowTitle(tr("Plumb Studio") + QStringLiteral(" - ") + QFileInfo(path).fileName());
  });

  QSettings settings;
  resize(1400, 900);
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  if (!restoreState(settings.value(QStringLiteral("window/state")).toByteArray())) {
    resizeDocks({reviewDock}, {320}, Qt::Vertical);
    resizeDocks({treeDock, packDock}, {280, 340}, Qt::Horizontal);
  }
  updateActions();
}

void MainWindow::connectPackPanel() {
  connect(pack_, &PackPanel::buildRequested, this, [this] {
    const QString path =
        dialogs_->saveFileName(this, tr("Save pack as"), tr("Plumb packs (*.plumbpack)"));
    if (!path.isEmpty()) buildPack(path);
  });
  connect(pack_, &PackPanel::cancelRequested, cancel_, &QAction::trigger);
  connect(pack_, &PackPanel::shellRequested, this, &MainWindow::showShell);
  connect(pack_, &PackPanel::renameRequested, this, [this](int index, const QString& name) {
    WorkspaceEdits next = document_->edits();
    next.names[index] = name.toStdString();
    editWorkspaces(tr("Rename workspace to %1").arg(name), next);
  });
  connect(pack_, &PackPanel::includeRequested, this, [this](int index, bool included) {
    WorkspaceEdits next = document_->edits();
    if (included)
      next.excluded.erase(index);
    else
      next.excluded.insert(index);
    editWorkspaces(included ? tr("Include workspace") : tr("Leave out workspace"), next);
  });
  connect(pack_, &PackPanel::writeEditsRequested, this, &MainWindow::writeEditedPack);
  connect(pack_, &PackPanel::previewRequested, this, &MainWindow::previewWorkspaces);
  connect(pack_, &PackPanel::mergeRequested, this, [this](int first, int second) {
    regroupWorkspaces({WorkspaceRegrouping::Kind::Merge, first, second});
  });
  connect(pack_, &PackPanel::splitRequested, this, [this](int index) {
    regroupWorkspaces({WorkspaceRegrouping::Kind::Split, index, 0});
  });
}

void MainWindow::connectReviewPanel() {
  connect(review_, &ReviewPanel::frameChosen, this, &MainWindow::showFrame);
  connect(review_, &ReviewPanel::reregisterRequested, this, [this] {
    if (!document_->sessionFolder().isEmpty()) openSession(document_->sessionFolder());
  });
  connect(review_, &ReviewPanel::applyNudgeRequested, this, [this] {
    if (document_->review()) openSession(document_->sessionFolder(), nudgedReviewPose());
  });
  connect(review_, &ReviewPanel::nudged, this, &MainWindow::showAlignmentFeedback);
  connect(review_, &ReviewPanel::alignInRoomRequested, this, [this] {
    const int room = pack_->workspaces()->currentRow();
    if (room < 0) {
      dialogs_->error(this, tr("Align by hand"),
                      tr("Select the room the session was recorded in, in the Pack dock's list "
                         "of workspaces, then try again."));
      return;
    }
    alignInRoom(room);
  });
}

void MainWindow::connectDevicesPanel() {
  connect(devices_, &DevicesPanel::addRequested, this, &MainWindow::addDevice);
  connect(devices_, &DevicesPanel::refreshRequested, this, &MainWindow::refreshSessions);
  connect(devices_, &DevicesPanel::pushRequested, this, &MainWindow::pushToDevice);
  connect(devices_, &DevicesPanel::deleteRequested, this, &MainWindow::deleteFromDevice);
  connect(devices_, &DevicesPanel::pullRequested, this, [this](const QString& session) {
    const QString folder = dialogs_->existingFolder(this, tr("Pull the session into"));
    if (!folder.isEmpty()) pullFromDevice(session, folder);
  });
}

MainWindow::~MainWindow() = default;

QString MainWindow::aboutText() const {
  QStringList libraries{QStringLiteral("Qt ") + QString::fromLatin1(qVersion()),
                        QStringLiteral("VTK ") + SceneView::vtkVersion()};
  for (const auto& [name, version] : desktopLibraryVersions())
    libraries << QString::fromStdString(name) + QLatin1Char(' ') + QString::fromStdString(version);
  return tr("<h3>Plumb Studio %1</h3><p>Prepares construction sites for mixed reality and "
            "reviews what a HoloLens 2 recorded against the building model.</p><p>Built with "
            "%2.</p>")
      .arg(QStringLiteral(PLUMB_VERSION_STRING), libraries.join(QStringLiteral(", ")));
}

void MainWindow::about() {
  QMessageBox::about(this, tr("About Plumb Studio"), aboutText());
}

bool MainWindow::busy() const {
  return task_ != nullptr;
}

void MainWindow::runTask(const QString& what, std::function<void(const Progress&)> work,
                         std::function<void()> done) {
  if (task_) {
    dialogs_->error(this, tr("Busy"),
                    tr("Wait for %1 to finish, or cancel it (Esc).").arg(taskName_));
    return;
  }
  taskName_ = what;
  task_ = new BackgroundTask(std::move(work), this);
  status_->setText(what + QStringLiteral("..."));
  progress_->setValue(0);
  progress_->show();
  pack_->setRunning(true);
  updateActions();
  connect(task_, &BackgroundTask::progressed, this, [this](const QString& stage, double fraction) {
    status_->setText(taskName_ + QStringLiteral(": ") + stage);
    progress_->setValue(int(fraction * 1000));
    pack_->setProgress(stage, fraction);
  });
  connect(task_, &BackgroundTask::finished, this,
          [this, what, done = std::move(done)](const QString& error, bool cancelled) {
            task_->deleteLater();
            task_ = nullptr;
            progress_->hide();
            pack_->setRunning(false);
            pack_->setProgress(QString(), 0);
            if (cancelled) {
              status_->setText(tr("%1: cancelled, nothing was written.").arg(what));
            } else if (!error.isEmpty()) {
              status_->setText(tr("%1 failed.").arg(what));
              dialogs_->error(this, tr("%1 failed").arg(what), error);
            } else {
              status_->setText(tr("%1: done.").arg(what));
              done();
            }
            updateActions();
            emit taskFinished(what, cancelled ? tr("cancelled") : error);
          });
  task_->start();
}

std::optional<std::array<double, 6>> MainWindow::selectionBox() const {
  constexpr double kMarginM = 0.5;
  std::optional<std::array<double, 6>> box = scene_->elementBounds(tree_->selectedElement());
  const int workspace = pack_->workspaces()->currentRow();
  if (!box && document_->regrouped() && document_->model() && workspace >= 0 &&
      std::size_t(workspace) < document_->regrouped()->workspaces.size()) {
    const PackWorkspace& w = document_->regrouped()->workspaces[std::size_t(workspace)];
    const Vec3d shift = document_->regrouped()->origin - document_->model()->origin;
    box = std::array<double, 6>{};
    for (int k = 0; k < 3; ++k) {
      (*box)[2 * std::size_t(k)] = double(w.boundsMin[k]) + shift[k];
      (*box)[2 * std::size_t(k) + 1] = double(w.boundsMax[k]) + shift[k];
    }
  }
  if (box)
    for (std::size_t k = 0; k < 6; ++k) (*box)[k] += (k % 2 ? kMarginM : -kMarginM);
  return box;
}

void MainWindow::updateActions() {
  const bool idle = task_ == nullptr;
  openModel_->setEnabled(idle);
  openPack_->setEnabled(idle);
  buildPack_->setEnabled(idle && document_->model() != nullptr);
  placeMarker_->setEnabled(idle && document_->model() && document_->regrouped());
  markerSheet_->setEnabled(idle && document_->regrouped() &&
                           !document_->regrouped()->markers.empty());
  pack_->buildButton()->setEnabled(idle && document_->model() != nullptr);
  const bool packOpen = !document_->packPath().isEmpty();
  openSession_->setEnabled(idle && document_->model() && packOpen);
  exportReport_->setEnabled(idle && document_->review() != nullptr);
  cancel_->setEnabled(!idle);
  devices_->setBusy(!idle, packOpen);
}

void MainWindow::selectElement(int element) {
  scene_->highlightElement(element);
  if (document_->model() && element >= 0 &&
      std::size_t(element) < document_->model()->elements.size()) {
    const ModelElement& e = document_->model()->elements[std::size_t(element)];
    status_->setText(QStringLiteral("%1  %2  %3")
                         .arg(QString::fromStdString(e.type), QString::fromStdString(e.name),
                              QString::fromStdString(e.globalId)));
  }
}

void MainWindow::openModel(const QString& path) {
  auto result = std::make_shared<Model>();
  auto preparer = std::make_shared<std::shared_ptr<SitePreparer>>();
  const std::string file = path.toStdString();
  runTask(
      tr("Opening %1").arg(QFileInfo(path).fileName()),
      [result, preparer, file](const Progress& progress) {
        *result = importModel(file, ImportOptions{}, progress);
        progress.update("indexing the model for ray casting", 1.0);
        *preparer = makePreparer(result);
      },
      [this, result, preparer, path] {
        const bool expected = document_->setModel(path, result, *preparer);
        pack_->setModelOpen(true);
        if (document_->regrouped()) showWorkspaces();
        document_->clearReview();
        scene_->showModel(document_->model());
        tree_->showModel(*document_->model());
        if (!expected)
          dialogs_->error(this, tr("The model has changed"),
                          tr("%1 is not the file the project was saved with (its SHA-256 "
                             "differs). Build the pack again before pushing it.")
                              .arg(path));
        status_->setText(tr("%1: %2 elements, %3 triangles.")
                             .arg(QFileInfo(path).fileName())
                             .arg(document_->model()->elements.size())
                             .arg(document_->model()->mesh.triangles.size()));
        openNext(document_->takeStepAfterModel());
      });
}

void MainWindow::openNext(const SiteDocument::NextStep& next) {
  if (next.kind == SiteDocument::NextStep::Kind::None) return;
  const bool pack = next.kind == SiteDocument::NextStep::Kind::OpenPack;
  QMetaObject::invokeMethod(
      this, [this, pack, path = next.path] { pack ? openPack(path) : openSession(path); },
      Qt::QueuedConnection);
}

void MainWindow::openPack(const QString& path) {
  auto pack = std::make_shared<Pack>();
  const std::string file = path.toStdString();
  runTask(
      tr("Reading the pack %1").arg(QFileInfo(path).fileName()),
      [pack, file](const Progress&) { *pack = readPackFile(file); },
      [this, pack, path] {
        document_->setPackPath(path);
        setPack(pack);
        pack_->setSummary(tr("%1: %2 workspaces, verified (SHA-256 %3).")
                              .arg(QFileInfo(path).fileName())
                              .arg(pack->workspaces.size())
                              .arg(QString::fromStdString(pack->contentSha256).left(16)));
        if (const std::optional<WorkspaceEdits> edits = document_->takePendingEdits())
          QMetaObject::invokeMethod(
              this, [this, edits = *edits] { applyProjectEdits(edits); }, Qt::QueuedConnection);
        openNext(document_->takeStepAfterPack());
      });
}

void MainWindow::buildPack(const QString& packPath) {
  if (!document_->model() || !document_->preparer()) return;
  const auto preparer = document_->preparer();
  auto outcome = std::make_shared<PrepareOutcome>();
  PrepareRequest request;
  request.modelPath = document_->modelPath();
  request.packPath = packPath;
  try {
    request.parameters = pack_->parameters();
  } catch (const Error& e) {
    dialogs_->error(this, tr("Invalid parameter"), QString::fromStdString(e.detail()));
    return;
  }
  runTask(
      tr("Building the pack"),
      [outcome, request, preparer](const Progress& progress) {
        *outcome = runPrepare(request, *preparer, progress);
      },
      [this, outcome, packPath] {
        document_->setPackPath(packPath);
        SitePreparation& prep = outcome->preparation;
        setPack(std::make_shared<Pack>(std::move(prep.pack)));
        std::vector<Vec3f> probes;
        std::vector<int> workspace;
        for (std::size_t i = 0; i < prep.probes.positions.size(); ++i) {
          if (prep.workspaceOfProbe[i] < 0) continue;
          probes.push_back(prep.probes.positions[i]);
          workspace.push_back(prep.workspaceOfProbe[i]);
        }
        scene_->showProbes(probes, workspace);
        std::size_t base = 0, fine = 0, coarse = 0;
        for (const PackWorkspace& w : document_->pack()->workspaces) {
          base += w.levels[0].points.size();
          fine += w.levels[1].points.size();
          coarse += w.levels[2].points.size();
        }
        pack_->setSummary(tr("%1 workspaces; points base %2, fine %3, coarse %4; %5 MB, "
                             "built in %6 s.")
                              .arg(document_->pack()->workspaces.size())
                              .arg(base)
                              .arg(fine)
                              .arg(coarse)
                              .arg(double(outcome->packBytes) / 1e6, 0, 'f', 1)
                              .arg(outcome->totalSeconds, 0, 'f', 1));
        status_->setText(tr("Pack written to %1.").arg(packPath));
      });
}

Eigen::Matrix4d MainWindow::nudgedReviewPose() const {
  return document_->nudgedPose(review_->nudgeTranslation(), review_->nudgeYawDeg(),
                               review_->nudgePitchDeg(), review_->nudgeRollDeg());
}

std::optional<Fitness> MainWindow::liveAlignment() const {
  if (!document_->alignment()) return std::nullopt;
  return document_->alignment()->at(nudgedReviewPose());
}

void MainWindow::showAlignmentFeedback() {
  const std::shared_ptr<const AlignmentFeedback> alignment = document_->alignment();
  if (!alignment) {
    review_->setAlignmentFeedback(QString());
    return;
  }
  const Fitness now = alignment->at(nudgedReviewPose());
  const Fitness reviewed = alignment->at(document_->reviewPose());
  review_->setAlignmentFeedback(tr("fitness %1, RMSE %2 mm (reviewed pose: %3, %4 mm)")
                                    .arg(now.share, 0, 'f', 3)
                                    .arg(now.rmse * 1000, 0, 'f', 1)
                                    .arg(reviewed.share, 0, 'f', 3)
                                    .arg(reviewed.rmse * 1000, 0, 'f', 1));
}

void MainWindow::openSession(const QString& folder,
                             const std::optional<Eigen::Matrix4d>& manualPose,
                             std::optional<int> room) {
  if (!document_->model() || document_->packPath().isEmpty()) {
    dialogs_->error(this, tr("Open a session"),
                    tr("A review needs the model and its pack: open or build the pack first."));
    return;
  }
  auto outcome = std::make_shared<ReviewOutcome>();
  auto feedback = std::make_shared<std::shared_ptr<const AlignmentFeedback>>();
  ReviewRequest request;
  request.modelPath = document_->modelPath();
  request.registration.packPath = document_->packPath();
  request.registration.sessionFolder = folder;
  request.manualPose = manualPose;
  request.recordManualPose = manualPose.has_value();
  request.manualRoom = document_->startReview(folder, room, manualPose.has_value());
  try {
    request.review.tolerances = tolerancePreset(review_->tolerancePreset().toStdString());
  } catch (const Error& e) {
    dialogs_->error(this, tr("Tolerances"), QString::fromStdString(e.detail()));
    return;
  }
  request.registration.keepRecording = true;            // for the timeline
  request.registration.keepRegisteredWorkspace = true;  // for the live alignment feedback
  runTask(
      tr("Reviewing %1").arg(QFileInfo(folder).fileName()),
      [outcome, feedback, request](const Progress& progress) {
        *outcome = runReview(request, progress);
        *feedback = std::make_shared<const AlignmentFeedback>(outcome->registration);
      },
      [this, outcome, feedback, folder] {
        document_->setReview(folder, outcome, *feedback);
        showReview();
      });
}

void MainWindow::showReview() {
  const std::shared_ptr<const ReviewOutcome> outcome = document_->review();
  review_->resetNudge();
  // As the reports show them: points with no element are grey and not counted.
  const std::vector<float> shown = shownDeviations(outcome->deviations);
  scene_->showDeviations(outcome->points, shown, kDefaultDeviationRangeM);
  const std::optional<std::array<double, 6>> room = bulkBounds(outcome->points);
  if (room && document_->reviewMovedRoom()) scene_->frameBox(*room);  // not the whole site
  review_->setDeviations(binDeviations(shown));
  scene_->showPath(document_->timeline()->path());
  review_->setFrameCount(int(document_->timeline()->frames()));
  showFrame(0);
  review_->showReview(outcome->model, outcome->elements, reviewSummary());
  status_->setText(tr("Session %1 reviewed: %2 elements in view.")
                       .arg(QFileInfo(document_->sessionFolder()).fileName())
                       .arg(review_->rows()->rowCount()));
}

QString MainWindow::reviewSummary() const {
  const SiteDocument::ReviewFigures f = document_->reviewFigures();
  QString text;
  switch (f.method) {
    case AlignmentMethod::ByHand:
      text =
          tr("Aligned by hand in %1 (engine: fitness %2, RMSE %3 mm, margin %4); "
             "uncertainty %5 mm.");
      break;
    case AlignmentMethod::Markers:
      text =
          tr("Placed by QR markers in %1: fitness %2, RMSE %3 mm, margin %4; "
             "uncertainty %5 mm.");
      break;
    case AlignmentMethod::Hybrid:
      text =
          tr("Registered in %1 from QR markers refined on the geometry: fitness %2, RMSE %3 "
             "mm, margin %4; uncertainty %5 mm.");
      break;
    case AlignmentMethod::Geometry:
      text =
          tr("Registered in %1: fitness %2, RMSE %3 mm, margin to the runner-up %4; "
             "uncertainty %5 mm.");
      break;
  }
  return text.arg(f.room)
      .arg(f.fitness, 0, 'f', 3)
      .arg(f.inlierRmseM * 1000, 0, 'f', 1)
      .arg(f.margin, 0, 'f', 3)
      .arg(f.translationSigmaM * 1000, 0, 'f', 1);
}

void MainWindow::alignInRoom(int room) {
  const QString session = document_->attemptedSession();
  if (session.isEmpty()) {
    dialogs_->error(this, tr("Align by hand"), tr("Open the session first (File > Open Session)."));
    return;
  }
  openSession(session, std::nullopt, room);
}

void MainWindow::exportReport(const QString& path) {
  const std::shared_ptr<const ReviewOutcome> review = document_->review();
  if (!review) return;
  ReviewReportOptions options;
  options.modelPath = document_->modelPath().toStdString();
  options.sessionFolder = document_->sessionFolder().toStdString();
  // The file's ending chooses the format; any other ending gets the PDF.
  const ReviewExport out{reviewFormatOf(path).value_or(ReviewFormat::Pdf), path.toStdString()};
  runTask(
      tr("Exporting %1").arg(QFileInfo(path).fileName()),
      [review, options, out](const Progress& progress) {
        exportReview(*review, {out}, options, progress);
      },
      [this, path] { status_->setText(tr("Exported %1.").arg(path)); });
}

void MainWindow::openDemo(const QString& folder) {
  const QDir dir(folder);
  const QString model = dir.filePath(QStringLiteral("site/model.glb"));
  const QString pack = dir.filePath(QStringLiteral("site.plumbpack"));
  const QString session = dir.filePath(QStringLiteral("session"));
  if (!QFileInfo::exists(model) || !QFileInfo::exists(pack) || !QFileInfo::exists(session)) {
    dialogs_->error(this, tr("Demo"),
                    tr("The sample site is not in %1 yet. Run 'plumb demo -o %1' first (it "
                       "generates the site, its pack and a recorded session).")
                        .arg(folder));
    return;
  }
  document_->demoOpened(pack, session);
  openModel(model);
}

void MainWindow::showFrame(int frame) {
  const std::shared_ptr<const SessionTimeline> timeline = document_->timeline();
  if (!timeline || frame < 0 || std::size_t(frame) >= timeline->frames()) return;
  const TimelineFrame f = timeline->frame(std::size_t(frame));
  scene_->showFrame(f.eye, f.farCorners, f.points);
}

void MainWindow::saveProject(const QString& path) {
  SiteProject project = document_->project(
      document_->model() ? QString::fromStdString(document_->model()->sha256) : QString());
  try {
    project.parameters = pack_->parameters();
    for (const device::DeviceProfile& d : device::loadProfiles()) project.devices << d.name;
    project.edits = document_->edits();
    saveSiteProject(project, path);
  } catch (const Error& e) {
    dialogs_->error(this, tr("Save the project"), userMessage(e));
    return;
  } catch (const device::DeviceError& e) {
    dialogs_->error(this, tr("Save the project"), e.message());
    return;
  }
  document_->setProjectPath(path);
  status_->setText(tr("Project saved to %1.").arg(path));
}

void MainWindow::openProject(const QString& path) {
  SiteProject project;
  try {
    project = loadSiteProject(path);
  } catch (const Error& e) {
    dialogs_->error(this, tr("Open a project"), userMessage(e));
    return;
  }
  document_->projectOpened(project, path);
  pack_->setParameters(project.parameters);
  if (!project.modelPath.isEmpty()) openModel(project.modelPath);
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentProjects")).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 8) recent.removeLast();
  settings.setValue(QStringLiteral("recentProjects"), recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recent_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentProjects")).toStringList();
  for (const QString& path : recent)
    recent_->addAction(QFileInfo(path).fileName(), this, [this, path] { openProject(path); })
        ->setToolTip(path);
  recent_->setEnabled(!recent.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (task_) task_->cancel();
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  event->accept();
}

}  // namespace plumb::studio
