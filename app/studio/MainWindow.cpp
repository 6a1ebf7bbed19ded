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
#include "core/PrepareJob.h"
#include "core/SessionTimeline.h"
#include "core/SiteProject.h"
#include "desktop/LibraryVersions.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/pack/PackWriter.h"
#include "desktop/prep/SitePreparer.h"
#include "device/DeviceError.h"
#include "headset/common/AtomicFile.h"
#include "headset/pack/PackReader.h"
#include "report/ReviewExport.h"
#include "report/ReviewPresentation.h"
#include "report/ReviewReport.h"
#include "studio/DeviceWork.h"
#include "studio/DevicesPanel.h"
#include "studio/Language.h"
#include "studio/ModelTreePanel.h"
#include "studio/PackPanel.h"
#include "studio/ReviewPanel.h"
#include "studio/ReviewWork.h"
#include "studio/SceneView.h"
#include "studio/TaskRunner.h"
#include "studio/TopicsPanel.h"
#include "studio/WorkspaceWork.h"
#include "studio/document/SiteDocument.h"

// Resources compiled into the static studio library are registered by hand.
static void initStudioResources() {
  Q_INIT_RESOURCE(plumb);
  Q_INIT_RESOURCE(translations);
}

namespace plumb::studio {
namespace {

std::shared_ptr<SitePreparer> makePreparer(const std::shared_ptr<const Model>& model) {
  // The preparer refers to the model: it keeps it alive.
  return {new SitePreparer(*model), [model](SitePreparer* preparer) { delete preparer; }};
}

}  // namespace

MainWindow::MainWindow(std::unique_ptr<Dialogs> dialogs, QWidget* parent)
    : QMainWindow(parent), dialogs_(std::move(dialogs)), progress_(new QProgressBar(this)) {
  initStudioResources();
  parts_.window = this;
  parts_.dialogs = dialogs_.get();
  parts_.document = new SiteDocument(this);
  parts_.scene = new SceneView(this);
  parts_.tree = new ModelTreePanel(this);
  parts_.pack = new PackPanel(this);
  parts_.review = new ReviewPanel(this);
  parts_.devices = new DevicesPanel(this);
  parts_.topics = new TopicsPanel(this);
  parts_.status = new QLabel(tr("Open a model to start (File > Open Model)."), this);
  parts_.undo = new QUndoStack(this);
  parts_.tasks = new TaskRunner(this, dialogs_.get(), parts_.status, progress_);
  setWindowTitle(tr("Plumb Studio"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/plumb.svg")));
  setCentralWidget(parts_.scene);
  // Long texts must not resize anything (which would render the 3D view again).
  parts_.status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->hide();
  statusBar()->addWidget(parts_.status, 1);
  statusBar()->addPermanentWidget(progress_);
  workspaces_ = new WorkspaceWork(parts_);
  reviews_ = new ReviewWork(parts_);
  devices_ = new DeviceWork(parts_);
  createActions();
  createDocks();
  connectParts();
  updateActions();
}

void MainWindow::createDocks() {
  const auto dock = [this](QWidget* panel, const QString& title, const char* name,
                           Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(QString::fromLatin1(name));
    d->setWidget(panel);
    addDockWidget(area, d);
    return d;
  };
  QDockWidget* treeDock = dock(parts_.tree, tr("Model"), "modelDock", Qt::LeftDockWidgetArea);
  QDockWidget* packDock = dock(parts_.pack, tr("Pack"), "packDock", Qt::RightDockWidgetArea);
  QDockWidget* reviewDock =
      dock(parts_.review, tr("Review"), "reviewDock", Qt::BottomDockWidgetArea);
  QDockWidget* devicesDock =
      dock(parts_.devices, tr("Devices"), "devicesDock", Qt::RightDockWidgetArea);
  // Beside the Pack and Devices docks: below, a tab bar would take the Review dock's rows.
  QDockWidget* topicsDock =
      dock(parts_.topics, tr("Topics"), "topicsDock", Qt::RightDockWidgetArea);
  // The right docks run the window's full height: the Pack dock's parameters need it.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  tabifyDockWidget(packDock, devicesDock);
  tabifyDockWidget(devicesDock, topicsDock);
  packDock->raise();
  auto* view = menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"));
  for (QDockWidget* d : {treeDock, packDock, devicesDock, reviewDock, topicsDock})
    view->addAction(d->toggleViewAction());
  QSettings settings;
  resize(1400, 900);
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  if (!restoreState(settings.value(QStringLiteral("window/state")).toByteArray())) {
    resizeDocks({reviewDock}, {320}, Qt::Vertical);
    resizeDocks({treeDock, packDock}, {280, 340}, Qt::Horizontal);
  }
}

void MainWindow::connectParts() {
  SceneView* scene = parts_.scene;
  ModelTreePanel* tree = parts_.tree;
  connect(tree, &ModelTreePanel::elementSelected, this, &MainWindow::selectElement);
  connect(tree, &ModelTreePanel::visibilityChanged, scene, &SceneView::setElementVisibility);
  connect(scene, &SceneView::surfacePicked, this, [this](int element, const Vec3d& point) {
    workspaces_->placeMarkerAt(element, point, markerSize_->value());
  });
  connect(scene, &SceneView::measured, this, [this](double metres) {
    parts_.status->setText(tr("Distance: %1 m").arg(metres, 0, 'f', 3));
  });
  connect(scene, &SceneView::elementPicked, this, [tree, scene](int e) {
    tree->selectElement(e);
    scene->highlightElement(e);
  });
  const auto flyTo = [tree, scene](int e) {
    tree->selectElement(e);
    scene->flyToElement(e);
  };
  connect(parts_.review, &ReviewPanel::elementActivated, this, flyTo);
  connect(parts_.topics, &TopicsPanel::elementActivated, this, flyTo);
  PackPanel* pack = parts_.pack;
  connect(pack, &PackPanel::buildRequested, this, [this] {
    const QString path =
        dialogs_->saveFileName(this, tr("Save pack as"), tr("Plumb packs (*.plumbpack)"));
    if (!path.isEmpty()) buildPack(path);
  });
  connect(pack, &PackPanel::cancelRequested, cancel_, &QAction::trigger);
  connect(parts_.tasks, &TaskRunner::started, this, [this, pack] {
    pack->setRunning(true);
    updateActions();
  });
  connect(parts_.tasks, &TaskRunner::progressed, pack, &PackPanel::setProgress);
  connect(parts_.tasks, &TaskRunner::stopped, this, [pack] {
    pack->setRunning(false);
    pack->setProgress(QString(), 0);
  });
  connect(parts_.tasks, &TaskRunner::finished, this,
          [this](const QString& what, const QString& error) {
            updateActions();
            emit taskFinished(what, error);
          });
  connect(workspaces_, &WorkspaceWork::workspacesChanged, this, &MainWindow::updateActions);
  connect(devices_, &DeviceWork::devicesChanged, this, &MainWindow::updateActions);
  connect(parts_.document, &SiteDocument::filesChanged, this, &MainWindow::updateActions);
  connect(parts_.document, &SiteDocument::projectPathChanged, this, [this](const QString& path) {
    rememberRecent(path);
    setWindowTitle(tr("Plumb Studio") + QStringLiteral(" - ") + QFileInfo(path).fileName());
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
  return parts_.tasks->busy();
}

std::optional<std::array<double, 6>> MainWindow::selectionBox() const {
  constexpr double kMarginM = 0.5;
  std::optional<std::array<double, 6>> box =
      parts_.scene->elementBounds(parts_.tree->selectedElement());
  const int workspace = parts_.pack->workspaces()->currentRow();
  if (!box && parts_.document->regrouped() && parts_.document->model() && workspace >= 0 &&
      std::size_t(workspace) < parts_.document->regrouped()->workspaces.size()) {
    const PackWorkspace& w = parts_.document->regrouped()->workspaces[std::size_t(workspace)];
    const Vec3d shift = parts_.document->regrouped()->origin - parts_.document->model()->origin;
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
  const bool idle = !parts_.tasks->busy();
  openModel_->setEnabled(idle);
  openPack_->setEnabled(idle);
  buildPack_->setEnabled(idle && parts_.document->model() != nullptr);
  placeMarker_->setEnabled(idle && parts_.document->model() && parts_.document->regrouped());
  markerSheet_->setEnabled(idle && parts_.document->regrouped() &&
                           !parts_.document->regrouped()->markers.empty());
  parts_.pack->buildButton()->setEnabled(idle && parts_.document->model() != nullptr);
  const bool packOpen = !parts_.document->packPath().isEmpty();
  openSession_->setEnabled(idle && parts_.document->model() && packOpen);
  exportReport_->setEnabled(idle && parts_.document->review() != nullptr);
  updateTopics_->setEnabled(idle && parts_.document->review() != nullptr);
  cancel_->setEnabled(!idle);
  parts_.devices->setBusy(!idle, packOpen);
}

void MainWindow::selectElement(int element) {
  parts_.scene->highlightElement(element);
  if (parts_.document->model() && element >= 0 &&
      std::size_t(element) < parts_.document->model()->elements.size()) {
    const ModelElement& e = parts_.document->model()->elements[std::size_t(element)];
    parts_.status->setText(QStringLiteral("%1  %2  %3")
                               .arg(QString::fromStdString(e.type), QString::fromStdString(e.name),
                                    QString::fromStdString(e.globalId)));
  }
}

void MainWindow::openModel(const QString& path) {
  auto result = std::make_shared<Model>();
  auto preparer = std::make_shared<std::shared_ptr<SitePreparer>>();
  const std::string file = path.toStdString();
  parts_.tasks->run(
      tr("Opening %1").arg(QFileInfo(path).fileName()),
      [result, preparer, file](const Progress& progress) {
        *result = importModel(file, ImportOptions{}, progress);
        progress.update("indexing the model for ray casting", 1.0);
        *preparer = makePreparer(result);
      },
      [this, result, preparer, path] {
        const bool expected = parts_.document->setModel(path, result, *preparer);
        parts_.pack->setModelOpen(true);
        if (parts_.document->regrouped()) workspaces_->showWorkspaces();
        parts_.document->clearReview();
        parts_.scene->showModel(parts_.document->model());
        parts_.tree->showModel(*parts_.document->model());
        if (!expected)
          dialogs_->error(this, tr("The model has changed"),
                          tr("%1 is not the file the project was saved with (its SHA-256 "
                             "differs). Build the pack again before pushing it.")
                              .arg(path));
        parts_.status->setText(tr("%1: %2 elements, %3 triangles.")
                                   .arg(QFileInfo(path).fileName())
                                   .arg(parts_.document->model()->elements.size())
                                   .arg(parts_.document->model()->mesh.triangles.size()));
        openNext(parts_.document->takeStepAfterModel());
      });
}

void MainWindow::openNext(const SiteDocument::NextStep& next) {
  using Kind = SiteDocument::NextStep::Kind;
  if (next.kind == Kind::None) return;
  QMetaObject::invokeMethod(
      this,
      [this, kind = next.kind, path = next.path] {
        if (kind == Kind::OpenPack) openPack(path);
        if (kind == Kind::OpenSession) reviews_->openSession(path);
        if (kind == Kind::OpenTopics) reviews_->openTopics(path);
      },
      Qt::QueuedConnection);
}

void MainWindow::openPack(const QString& path) {
  auto pack = std::make_shared<Pack>();
  const std::string file = path.toStdString();
  parts_.tasks->run(
      tr("Reading the pack %1").arg(QFileInfo(path).fileName()),
      [pack, file](const Progress&) { *pack = readPackFile(file); },
      [this, pack, path] {
        parts_.document->setPackPath(path);
        workspaces_->setPack(pack);
        parts_.pack->setSummary(tr("%1: %2 workspaces, verified (SHA-256 %3).")
                                    .arg(QFileInfo(path).fileName())
                                    .arg(pack->workspaces.size())
                                    .arg(QString::fromStdString(pack->contentSha256).left(16)));
        if (const std::optional<WorkspaceEdits> edits = parts_.document->takePendingEdits())
          QMetaObject::invokeMethod(
              this, [this, edits = *edits] { workspaces_->applyProjectEdits(edits); },
              Qt::QueuedConnection);
        openNext(parts_.document->takeStepAfterPack());
      });
}

void MainWindow::buildPack(const QString& packPath) {
  if (!parts_.document->model() || !parts_.document->preparer()) return;
  const auto preparer = parts_.document->preparer();
  auto outcome = std::make_shared<PrepareOutcome>();
  PrepareRequest request;
  request.modelPath = parts_.document->modelPath();
  request.packPath = packPath;
  try {
    request.parameters = parts_.pack->parameters();
  } catch (const Error& e) {
    dialogs_->error(this, tr("Invalid parameter"), QString::fromStdString(e.detail()));
    return;
  }
  parts_.tasks->run(
      tr("Building the pack"),
      [outcome, request, preparer](const Progress& progress) {
        *outcome = runPrepare(request, *preparer, progress);
      },
      [this, outcome, packPath] {
        parts_.document->setPackPath(packPath);
        SitePreparation& prep = outcome->preparation;
        workspaces_->setPack(std::make_shared<Pack>(std::move(prep.pack)));
        std::vector<Vec3f> probes;
        std::vector<int> workspace;
        for (std::size_t i = 0; i < prep.probes.positions.size(); ++i) {
          if (prep.workspaceOfProbe[i] < 0) continue;
          probes.push_back(prep.probes.positions[i]);
          workspace.push_back(prep.workspaceOfProbe[i]);
        }
        parts_.scene->showProbes(probes, workspace);
        std::size_t base = 0, fine = 0, coarse = 0;
        for (const PackWorkspace& w : parts_.document->pack()->workspaces) {
          base += w.levels[0].points.size();
          fine += w.levels[1].points.size();
          coarse += w.levels[2].points.size();
        }
        parts_.pack->setSummary(tr("%1 workspaces; points base %2, fine %3, coarse %4; %5 MB, "
                                   "built in %6 s.")
                                    .arg(parts_.document->pack()->workspaces.size())
                                    .arg(base)
                                    .arg(fine)
                                    .arg(coarse)
                                    .arg(double(outcome->packBytes) / 1e6, 0, 'f', 1)
                                    .arg(outcome->totalSeconds, 0, 'f', 1));
        parts_.status->setText(tr("Pack written to %1.").arg(packPath));
      });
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
  parts_.document->demoOpened(pack, session);
  openModel(model);
}

void MainWindow::saveProject(const QString& path) {
  SiteProject project = parts_.document->project(
      parts_.document->model() ? QString::fromStdString(parts_.document->model()->sha256)
                               : QString());
  try {
    project.parameters = parts_.pack->parameters();
    for (const device::DeviceProfile& d : device::loadProfiles()) project.devices << d.name;
    project.edits = parts_.document->edits();
    saveSiteProject(project, path);
  } catch (const Error& e) {
    dialogs_->error(this, tr("Save the project"), userMessage(e));
    return;
  } catch (const device::DeviceError& e) {
    dialogs_->error(this, tr("Save the project"), e.message());
    return;
  }
  parts_.document->setProjectPath(path);
  parts_.status->setText(tr("Project saved to %1.").arg(path));
}

void MainWindow::openProject(const QString& path) {
  SiteProject project;
  try {
    project = loadSiteProject(path);
  } catch (const Error& e) {
    dialogs_->error(this, tr("Open a project"), userMessage(e));
    return;
  }
  parts_.document->projectOpened(project, path);
  parts_.pack->setParameters(project.parameters);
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
  parts_.tasks->cancel();
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  event->accept();
}

}  // namespace plumb::studio
