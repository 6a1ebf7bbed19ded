// Plumb Studio's menus and toolbar: File (projects, model, pack, session, export), Edit (undo,
// find), View (camera, section, section box, measure), Tools (build, cancel, markers, language),
// Help.

#include <QAction>
#include <QActionGroup>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QToolBar>
#include <QUndoStack>

#include "headset/markers/Marker.h"
#include "studio/Language.h"
#include "studio/MainWindow.h"
#include "studio/ModelTreePanel.h"
#include "studio/PackPanel.h"
#include "studio/ReviewWork.h"
#include "studio/SceneView.h"
#include "studio/TaskRunner.h"
#include "studio/WorkspaceWork.h"
#include "studio/document/SiteDocument.h"

namespace plumb::studio {

void MainWindow::createActions() {
  createFileMenu();
  createEditMenu();
  QToolBar* toolbar = createViewMenu();
  createLanguageMenu(createToolsMenu(toolbar));
  updateRecentMenu();
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Plumb Studio"), this, &MainWindow::about);
}

void MainWindow::createFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open P&roject..."), this, [this] {
    const QString path =
        dialogs_->openFileName(this, tr("Open a project"), tr("Plumb projects (*.plumbsite)"));
    if (!path.isEmpty()) openProject(path);
  });
  recent_ = file->addMenu(tr("Recent Projects"));
  QAction* save = file->addAction(tr("&Save Project"), this, [this] {
    QString path = parts_.document->projectPath();
    if (path.isEmpty())
      path = dialogs_->saveFileName(this, tr("Save the project as"),
                                    tr("Plumb projects (*.plumbsite)"));
    if (!path.isEmpty()) saveProject(path);
  });
  save->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save Project &As..."), this, [this] {
    const QString path =
        dialogs_->saveFileName(this, tr("Save the project as"), tr("Plumb projects (*.plumbsite)"));
    if (!path.isEmpty()) saveProject(path);
  });
  file->addSeparator();
  openModel_ = file->addAction(tr("Open &Model..."), this, [this] {
    const QString path = dialogs_->openFileName(
        this, tr("Open a building model"),
        tr("Building models (*.ifc *.glb *.gltf *.fbx *.obj *.dae *.world);;All files (*)"));
    if (!path.isEmpty()) openModel(path);
  });
  openModel_->setShortcut(QKeySequence::Open);
  openPack_ = file->addAction(tr("Open &Pack..."), this, [this] {
    const QString path =
        dialogs_->openFileName(this, tr("Open a pack"), tr("Plumb packs (*.plumbpack)"));
    if (!path.isEmpty()) openPack(path);
  });
  openSession_ = file->addAction(tr("Open &Session..."), this, [this] {
    const QString folder = dialogs_->existingFolder(this, tr("Open a recorded session"));
    if (!folder.isEmpty()) reviews_->openSession(folder);
  });
  openSession_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  file->addSeparator();
  file->addAction(tr("Open &Topics (BCF)..."), this, [this] {
    const QString path = dialogs_->openFileName(this, tr("Open the site's topics"),
                                                tr("BCF archives (*.bcf *.bcfzip)"));
    if (!path.isEmpty()) reviews_->openTopics(path);
  });
  updateTopics_ = file->addAction(tr("&Update Topics from Review..."), this, [this] {
    QString input = parts_.document->topicsPath();
    if (input.isEmpty())
      input = dialogs_->openFileName(this, tr("The coordinator's topics"),
                                     tr("BCF archives (*.bcf *.bcfzip)"));
    if (input.isEmpty()) return;
    const std::optional<Dialogs::TopicUpdate> how =
        dialogs_->topicUpdate(this, QFileInfo(input).fileName());
    if (!how) return;
    const QString output = dialogs_->saveFileName(this, tr("Write the updated topics to"),
                                                  tr("BCF archives (*.bcf *.bcfzip)"));
    if (output.isEmpty()) return;
    std::optional<BcfVersion> version;
    if (how->version == Dialogs::TopicUpdate::Version::Bcf21) version = BcfVersion::V2_1;
    if (how->version == Dialogs::TopicUpdate::Version::Bcf30) version = BcfVersion::V3_0;
    reviews_->updateTopics(input, output, version, how->closeVerified);
  });
  exportReport_ = file->addAction(tr("&Export Report..."), this, [this] {
    const QString path = dialogs_->saveFileName(
        this, tr("Export the review"),
        tr("PDF report (*.pdf);;Element table (*.csv);;BCF 2.1 (*.bcf);;BCF 3.0 (*.bcfzip);;"
           "Deviation points (*.ply)"));
    if (!path.isEmpty()) reviews_->exportReport(path);
  });
  exportReport_->setShortcut(QKeySequence(QStringLiteral("Ctrl+E")));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
}

void MainWindow::createEditMenu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = parts_.undo->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = parts_.undo->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("&Find Element"), this, [this] { parts_.tree->searchField()->setFocus(); })
      ->setShortcut(QKeySequence::Find);
}

QToolBar* MainWindow::createViewMenu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName(QStringLiteral("viewMenu"));
  view->addAction(tr("&Reset Camera"), this, [this] { parts_.scene->resetCamera(); })
      ->setShortcut(QKeySequence(Qt::Key_Home));
  view->addAction(tr("&Hide Points"), this, [this] { parts_.scene->clearOverlay(); });
  // A horizontal section, as a plan cut: everything above the height is cut away.
  section_ = view->addAction(tr("&Section"), this, [this](bool on) {
    parts_.scene->setSection(on ? std::optional<double>(sectionHeight_->value()) : std::nullopt);
  });
  section_->setCheckable(true);
  section_->setShortcut(QKeySequence(Qt::Key_S));
  section_->setToolTip(tr("Cut the model away above the section height"));
  QToolBar* toolbar = addToolBar(tr("View"));
  toolbar->setObjectName(QStringLiteral("viewToolbar"));
  toolbar->addAction(section_);
  sectionHeight_ = new QDoubleSpinBox(toolbar);
  sectionHeight_->setRange(-1000, 1000);
  sectionHeight_->setDecimals(2);
  sectionHeight_->setSingleStep(0.1);
  sectionHeight_->setSuffix(QStringLiteral(" m"));
  sectionHeight_->setValue(1.2);
  sectionHeight_->setToolTip(tr("Section height (model frame)"));
  toolbar->addWidget(sectionHeight_);
  connect(sectionHeight_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double h) {
    if (section_->isChecked()) parts_.scene->setSection(h);
  });
  // A section box, as in a coordination viewer: only what lies around the selection is kept.
  sectionBox_ = view->addAction(tr("Section &Box Around Selection"), this, [this](bool on) {
    std::optional<std::array<double, 6>> box;
    if (on) box = selectionBox();
    if (on && !box) {
      sectionBox_->setChecked(false);
      parts_.status->setText(tr("Select an element or a workspace first."));
      return;
    }
    parts_.scene->setSectionBox(box);
  });
  sectionBox_->setCheckable(true);
  sectionBox_->setShortcut(QKeySequence(Qt::Key_B));
  sectionBox_->setToolTip(
      tr("Keep only what lies within a box around the selected element, or else the selected "
         "workspace, with a margin (B)"));
  toolbar->addAction(sectionBox_);
  QAction* measure = toolbar->addAction(tr("&Measure"), this, [this] {
    parts_.scene->startMeasuring();
    parts_.status->setText(tr("Measure: click two points on the model."));
  });
  measure->setShortcut(QKeySequence(Qt::Key_M));
  measure->setToolTip(tr("Measure the distance between two points on the model (M)"));
  view->addAction(measure);
  view->addSeparator();
  return toolbar;
}

QMenu* MainWindow::createToolsMenu(QToolBar* toolbar) {
  markerSize_ = new QDoubleSpinBox(toolbar);
  markerSize_->setRange(kMinMarkerSizeM, 1.0);
  markerSize_->setDecimals(3);
  markerSize_->setSingleStep(0.01);
  markerSize_->setSuffix(QStringLiteral(" m"));
  markerSize_->setValue(0.15);
  markerSize_->setToolTip(
      tr("Printed side of the next marker placed (0.10 to 0.25 m "
         "recommended; at least 0.05 m)"));
  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  buildPack_ = tools->addAction(tr("&Build Pack..."), parts_.pack, &PackPanel::buildRequested);
  buildPack_->setShortcut(QKeySequence(QStringLiteral("Ctrl+B")));
  cancel_ = tools->addAction(tr("&Cancel Task"), this, [this] { parts_.tasks->cancel(); });
  cancel_->setShortcut(QKeySequence(Qt::Key_Escape));
  tools->addSeparator();
  placeMarker_ = tools->addAction(tr("Place &Marker"), this, [this] {
    if (!parts_.document->regrouped() || !parts_.document->model()) return;
    parts_.scene->startPlacingMarker();
    parts_.status->setText(tr("Place a marker: click the wall (or floor) it goes on."));
  });
  placeMarker_->setShortcut(QKeySequence(Qt::Key_Q));
  placeMarker_->setToolTip(
      tr("Place a QR marker where you click on the model; it takes the surface's orientation "
         "and goes into the pack (Q)"));
  markerSheet_ = tools->addAction(tr("Export Marker &Sheet..."), this, [this] {
    const QString path =
        dialogs_->saveFileName(this, tr("Save the marker sheet as"), tr("PDF (*.pdf)"));
    if (!path.isEmpty()) workspaces_->exportMarkerSheet(path);
  });
  markerSheet_->setToolTip(
      tr("The pack's QR codes at their true printed size, one per page, "
         "with where each one goes"));
  toolbar->addSeparator();
  toolbar->addAction(placeMarker_);
  toolbar->addWidget(markerSize_);
  return tools;
}

void MainWindow::createLanguageMenu(QMenu* tools) {
  QMenu* language = tools->addMenu(tr("&Language"));
  auto* languages = new QActionGroup(this);
  const QString current = languageSetting();
  for (const auto& [code, name] : std::vector<std::pair<QString, QString>>{
           {QStringLiteral("en"), QStringLiteral("English")},
           {QStringLiteral("es"), QStringLiteral("Español")},
           {QStringLiteral("de"), QStringLiteral("Deutsch")}}) {
    QAction* a = language->addAction(name);
    a->setCheckable(true);
    a->setChecked(code == current);
    languages->addAction(a);
    a->setObjectName(QStringLiteral("language-") + code);
    connect(a, &QAction::triggered, this, [this, code = code] {
      setLanguageSetting(code);
      parts_.status->setText(tr("Plumb Studio speaks the new language from its next start."));
    });
  }
}

}  // namespace plumb::studio
