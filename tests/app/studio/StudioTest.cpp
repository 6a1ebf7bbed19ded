// Plumb Studio's main window driven as a user would, under Xvfb, one class per workflow: the
// model (select in the tree and in 3D, sections, measuring), the pack (build one with another
// probe spacing, edit, preview, merge and split, place a marker, cancel a build), the review of
// a recorded session (histogram, table, timeline, nudges, aligning by hand, reports), the
// Devices dock against the emulated headset, the project file, the demo folder, and the
// window's shell (bad input, languages, About). Each workflow has a window of its own and
// starts from one site made once by the command line. Each main view is saved as a screenshot
// artifact and checked for content; the longest event-loop stall during the pack build and the
// review is measured and printed.

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTranslator>
#include <QTreeView>
#include <QTreeWidget>
#include <QUndoStack>
#include <deque>

#include "core/ErrorText.h"
#include "core/SiteProject.h"
#include "desktop/deviation/Tolerances.h"
#include "desktop/import/ModelImporter.h"
#include "device/DeviceLink.h"
#include "device/DeviceProfiles.h"
#include "headset/pack/PackReader.h"
#include "headset/session/SessionLog.h"
#include "report/Bcf.h"
#include "report/ReviewPresentation.h"
#include "report/ReviewReport.h"
#include "studio/DeviceWork.h"
#include "studio/DevicesPanel.h"
#include "studio/Language.h"

#include "StudioTestSupport.h"
#include "report/Snapshot.h"
#include "studio/MainWindow.h"
#include "studio/ModelTreePanel.h"
#include "studio/PackPanel.h"
#include "studio/ReviewPanel.h"
#include "studio/ReviewWork.h"
#include "studio/SceneView.h"
#include "studio/TopicsPanel.h"
#include "studio/WorkspaceWork.h"
#include "studio/document/SiteDocument.h"

using plumb::studio::MainWindow;
using namespace studio_test;  // the dialog presets, the stall meter, the site fixture

// What every workflow has: a window of its own, sized as on a laptop, answering its dialogs
// from presets; a folder of its own for what it writes.
class StudioWorkflow : public QObject {
  Q_OBJECT

 protected:
  QTemporaryDir dir_;
  QString artifacts_ = QStringLiteral(PLUMB_ARTIFACT_DIR);
  DialogAnswers dialogs_;
  QStringList errors_;
  std::unique_ptr<MainWindow> window_;

  QString file(const QString& name) const { return QDir(dir_.path()).filePath(name); }
  static QString site(const QString& name) { return SiteFixture::file(name); }
  // What a tracker does: assigns a topic (Topic > AssignedTo, after CreationAuthor).
  static void assignAsATracker(const QString& archive, const std::string& guid,
                               const QString& who) {
    plumb::BcfArchive bcf = plumb::readBcf(archive.toStdString());
    for (plumb::XmlNode& topic : bcf.documents.at(guid + "/markup.bcf").children) {
      if (topic.name != QLatin1String("Topic")) continue;
      auto at = std::find_if(
          topic.children.begin(), topic.children.end(),
          [](const plumb::XmlNode& c) { return c.name == QLatin1String("CreationAuthor"); });
      topic.children.insert(at + 1, plumb::XmlNode(QStringLiteral("AssignedTo"), who));
    }
    plumb::writeBcfArchive(archive.toStdString(), bcf);
  }
  // File > Update Topics from Review on the topics the dock lists: a new archive, in the version
  // asked for, with the tracker's topic and one for each of the review's findings; it is the
  // project's topics from then on.
  void updatesTheTopicsFromTheReview(const QString& archive) {
    QAction* update = nullptr;
    for (QAction* a : window_->findChildren<QAction*>())
      if (a->text() == MainWindow::tr("&Update Topics from Review...")) update = a;
    QVERIFY(update != nullptr && update->isEnabled());
    const QString updated = file(QStringLiteral("updated-topics.bcf"));
    dialogs_.setNextTopicUpdate({DialogAnswers::TopicUpdate::Version::Bcf30, false});
    dialogs_.setNextFileName(updated);
    update->trigger();
    QVERIFY(waitFor(QStringLiteral("topics updated")));
    QCOMPARE(dialogs_.unused(), std::size_t(0));
    const plumb::BcfArchive written = plumb::readBcf(updated.toStdString());
    QCOMPARE(QString::fromStdString(written.versionId), QStringLiteral("3.0"));
    const std::size_t findings = plumb::reviewFindings(*window_->document()->review()).size();
    QCOMPARE(written.topics.size(), findings + 1);
    QCOMPARE(std::size_t(window_->parts().topics->table()->rowCount()), findings + 1);
    QCOMPARE(window_->document()->topicsPath(), updated);
    QVERIFY(plumb::readBcf(archive.toStdString()).topics.size() == 1);  // left as it was
    const QString project = file(QStringLiteral("topics.plumbsite"));
    window_->saveProject(project);
    QCOMPARE(plumb::loadSiteProject(project).topicsPath, updated);
  }
  bool waitFor(const QString& what, int timeoutMs = 240000) {
    QSignalSpy spy(window_.get(), &MainWindow::taskFinished);
    if (!spy.wait(timeoutMs)) return false;
    const QString error = spy.at(0).at(1).toString();
    if (!error.isEmpty()) qWarning("%s: %s", qPrintable(what), qPrintable(error));
    return error.isEmpty();
  }
  void screenshot(const QString& name) {
    // The events of the change (layouts, the view's render queued for them) are handled first.
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
    QDir().mkpath(artifacts_);
    QVERIFY(window_->grab().save(QDir(artifacts_).filePath(name + QStringLiteral("-window.png"))));
    const QImage view = window_->sceneView()->snapshot();
    QVERIFY(view.save(QDir(artifacts_).filePath(name + QStringLiteral("-3d.png"))));
    QVERIFY2(distinctColours(view) > 20,
             qPrintable(name + QStringLiteral(": the 3D view is blank")));
  }
  void openSiteModel() {
    window_->openModel(site(QStringLiteral("site/model.glb")));
    QVERIFY(waitFor(QStringLiteral("open model")));
  }
  void openSitePack() {
    openSiteModel();
    window_->openPack(site(QStringLiteral("site.plumbpack")));
    QVERIFY(waitFor(QStringLiteral("open pack")));
  }
  /// What the workflow starts from, once its window is up: the site's model by default.
  virtual void openSite() { openSiteModel(); }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    window_ = std::make_unique<MainWindow>(std::make_unique<PresetDialogs>(&dialogs_, &errors_));
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    openSite();
  }
  void init() { dialogs_.clear(); }
  void cleanup() {
    QVERIFY2(dialogs_.unused() == 0, "an answer was set for a dialog that never came");
  }
  void cleanupTestCase() { window_.reset(); }
};

// The model: the tree and the 3D view select together; types hidden, sections, measuring.
class ModelWorkflow : public StudioWorkflow {
  Q_OBJECT

 private slots:
  void opensTheModelAndSelectsInTreeAndView() {
    auto* tree = window_->modelTree();
    QVERIFY(tree->tree()->model()->rowCount() > 0);
    tree->searchField()->setText(QStringLiteral("Wall"));
    QVERIFY(tree->tree()->model()->rowCount() > 0);
    tree->searchField()->clear();
    // Picking in 3D selects in the tree.
    auto* vtk = window_->sceneView()->findChild<QVTKOpenGLNativeWidget*>();
    QVERIFY(vtk);
    const QPoint centre(vtk->width() / 2, vtk->height() / 2);
    QTest::mousePress(vtk, Qt::LeftButton, Qt::NoModifier, centre);
    QTest::mouseRelease(vtk, Qt::LeftButton, Qt::NoModifier, centre);
    QTRY_VERIFY(tree->selectedElement() >= 0);
    screenshot(QStringLiteral("1-site"));
    // The Pack dock shows its parameters, not one row behind a scroll bar.
    auto* parameters = window_->packPanel()->findChild<QScrollArea*>();
    QVERIFY(parameters);
    const int row = window_->packPanel()->field(QStringLiteral("probe"))->sizeHint().height();
    std::printf("pack parameters: %d px high, rows of %d px\n", parameters->viewport()->height(),
                row);
    QVERIFY2(parameters->viewport()->height() >= 6 * row, "the pack parameters are hidden");
  }

  void hidesTypesCutsASectionAndMeasures() {
    plumb::studio::SceneView* scene = window_->sceneView();
    const QImage whole = scene->snapshot();
    // The roof hidden by its type's check box: the view changes.
    window_->modelTree()->setShown(QStringLiteral("IfcSlab"), false);
    const QImage open = scene->snapshot();
    QVERIFY(open != whole);
    window_->sectionAction()->trigger();
    QVERIFY(window_->sectionAction()->isChecked());
    screenshot(QStringLiteral("1b-section"));
    window_->sectionAction()->trigger();
    window_->modelTree()->setShown(QStringLiteral("IfcSlab"), true);
    // A section box around one wall keeps that wall and what is near it.
    const plumb::Model model =
        plumb::importModel(site(QStringLiteral("site/model.glb")).toStdString());
    int wall = -1;
    for (std::size_t e = 0; e < model.elements.size() && wall < 0; ++e)
      if (model.elements[e].type == "IfcWall") wall = int(e);
    QVERIFY(wall >= 0);
    window_->modelTree()->selectElement(wall);
    QCOMPARE(window_->modelTree()->selectedElement(), wall);
    const QImage unboxed = scene->snapshot();
    window_->sectionBoxAction()->trigger();
    QVERIFY(window_->sectionBoxAction()->isChecked());
    const std::optional<std::array<double, 6>> box = window_->selectionBox();
    QVERIFY(box.has_value());
    QVERIFY((*box)[1] - (*box)[0] < 30 && (*box)[3] - (*box)[2] < 30);
    screenshot(QStringLiteral("1c-section-box"));
    QVERIFY(scene->snapshot() != unboxed);
    window_->sectionBoxAction()->trigger();
    QVERIFY(!window_->sectionBoxAction()->isChecked());
    // Two clicks on the model measure the distance between them.
    QSignalSpy measured(scene, &plumb::studio::SceneView::measured);
    scene->startMeasuring();
    auto* vtk = scene->findChild<QVTKOpenGLNativeWidget*>();
    const QPoint a(vtk->width() / 2 - 60, vtk->height() / 2),
        b(vtk->width() / 2 + 60, vtk->height() / 2 + 20);
    scene->clickAt(a);
    scene->clickAt(b);
    QCOMPARE(measured.count(), 1);
    const double metres = measured.at(0).at(0).toDouble();
    std::printf("measured %.3f m between two clicks\n", metres);
    QVERIFY(metres > 0.1 && metres < 100);
  }
};

// The pack: built with another probe spacing, edited, previewed, regrouped, a marker placed;
// a build cancelled writes nothing.
class PackWorkflow : public StudioWorkflow {
  Q_OBJECT

 private slots:
  void buildsAPackWithTheChangedProbeSpacing() {
    QDoubleSpinBox* probe = window_->packPanel()->field(QStringLiteral("probe"));
    QVERIFY(probe);
    probe->setValue(0.6);
    dialogs_.setNextFileName(file(QStringLiteral("gui.plumbpack")));
    StallMeter stalls;
    QTest::mouseClick(window_->packPanel()->buildButton(), Qt::LeftButton);
    QVERIFY(waitFor(QStringLiteral("build pack")));
    std::printf("longest event-loop stall while building the pack: %lld ms\n", stalls.longestMs());
    QCOMPARE(window_->document()->packPath(), file(QStringLiteral("gui.plumbpack")));
    QVERIFY(QFileInfo(file(QStringLiteral("gui.plumbpack"))).size() > 0);
    screenshot(QStringLiteral("2-workspaces"));
    // Each workspace's inner shell, previewed from the pack.
    QListWidget* workspaces = window_->packPanel()->workspaces();
    QVERIFY(workspaces->count() >= 2);
    workspaces->setCurrentRow(1);
    screenshot(QStringLiteral("2b-shell-base"));
    const QImage base = window_->sceneView()->snapshot();
    window_->packPanel()->findChild<QComboBox*>()->setCurrentIndex(3);  // by element
    screenshot(QStringLiteral("2c-shell-elements"));
    QVERIFY(window_->sceneView()->snapshot() != base);
    // Workspace edits, undoable: a rename, the last workspace left out (undone, redone),
    // written. (The session below stands in workspace 1, which stays.)
    const int rooms = workspaces->count();
    workspaces->item(0)->setText(QStringLiteral("Lobby"));
    workspaces->item(rooms - 1)->setCheckState(Qt::Unchecked);
    QCOMPARE(window_->undoStack()->count(), 2);
    window_->undoStack()->undo();
    QCOMPARE(workspaces->item(rooms - 1)->checkState(), Qt::Checked);
    window_->undoStack()->redo();
    QCOMPARE(workspaces->item(rooms - 1)->checkState(), Qt::Unchecked);
    QTest::mouseClick(window_->packPanel()->writeEditsButton(), Qt::LeftButton);
    QVERIFY(waitFor(QStringLiteral("write edited pack")));
    const plumb::Pack edited =
        plumb::readPackFile(file(QStringLiteral("gui.plumbpack")).toStdString());
    QCOMPARE(int(edited.workspaces.size()), rooms - 1);
    QCOMPARE(QString::fromStdString(edited.workspaces[0].name), QStringLiteral("Lobby"));
    QCOMPARE(workspaces->count(), rooms - 1);
  }

  void previewsTheLayoutAndMergesAndSplitsWorkspaces() {
    auto* panel = window_->packPanel();
    // A parameter change previews the layout by itself (live), recomputing what it affects.
    QVERIFY(panel->livePreview());
    panel->field(QStringLiteral("cluster-resolution"))->setValue(1.05);
    QVERIFY(waitFor(QStringLiteral("live preview")));
    const QString summary = panel->summary();
    QVERIFY2(summary.contains(QStringLiteral("sight lines")), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("probes and sight lines reused")),
             qPrintable(summary));
    screenshot(QStringLiteral("2d-layout-preview"));
    panel->field(QStringLiteral("cluster-resolution"))->setValue(1.0);
    QVERIFY(waitFor(QStringLiteral("live preview back")));

    // Merge two workspaces, undo, redo; split the merged one; undo both.
    QListWidget* workspaces = panel->workspaces();
    const int rooms = workspaces->count();
    QVERIFY(rooms >= 2);
    QVERIFY(!panel->mergeButton()->isEnabled());
    workspaces->clearSelection();
    workspaces->item(0)->setSelected(true);
    workspaces->item(1)->setSelected(true);
    QVERIFY(panel->mergeButton()->isEnabled());
    const std::size_t probes0 = window_->document()->regrouped()->workspaces[0].probes.size() +
                                window_->document()->regrouped()->workspaces[1].probes.size();
    StallMeter stalls;
    QTest::mouseClick(panel->mergeButton(), Qt::LeftButton);
    QVERIFY(waitFor(QStringLiteral("merge")));
    std::printf("longest event-loop stall while merging: %lld ms\n", stalls.longestMs());
    QCOMPARE(workspaces->count(), rooms - 1);
    QCOMPARE(window_->document()->regrouped()->workspaces[0].probes.size(), probes0);
    QVERIFY2(panel->summary().contains(QStringLiteral("0 shell rays cast anew")),
             qPrintable(panel->summary()));
    workspaces->setCurrentRow(0);
    screenshot(QStringLiteral("2e-merged-shell"));
    window_->undoStack()->undo();
    QCOMPARE(workspaces->count(), rooms);
    window_->undoStack()->redo();
    QCOMPARE(workspaces->count(), rooms - 1);
    workspaces->clearSelection();
    workspaces->item(0)->setSelected(true);
    QVERIFY(panel->splitButton()->isEnabled());
    QTest::mouseClick(panel->splitButton(), Qt::LeftButton);
    QVERIFY(waitFor(QStringLiteral("split")));
    QCOMPARE(workspaces->count(), rooms);
    QCOMPARE(window_->document()->edits().regroupings.size(), std::size_t(2));
    window_->undoStack()->undo();
    window_->undoStack()->undo();
    QCOMPARE(workspaces->count(), rooms);
    QVERIFY(window_->document()->edits().regroupings.empty());
    QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join(QLatin1Char('\n'))));
  }

  void placesAMarkerByClickingAndPrintsItsSheet() {
    // From above with the section on, the click in the middle of the view lands on a floor.
    window_->sceneView()->resetCamera();
    window_->sectionAction()->trigger();
    QVERIFY(window_->placeMarkerAction()->isEnabled());
    window_->placeMarkerAction()->trigger();
    auto* vtk = window_->sceneView()->findChild<QVTKOpenGLNativeWidget*>();
    const std::size_t before = window_->document()->regrouped()->markers.size();
    errors_.clear();
    // A few places near the middle: the first the pack's rooms see takes the marker.
    for (const QPoint& offset : {QPoint(0, 0), QPoint(30, 20), QPoint(-40, 10), QPoint(10, -30)}) {
      window_->sceneView()->clickAt(QPoint(vtk->width() / 2, vtk->height() / 2) + offset);
      if (window_->document()->regrouped()->markers.size() > before) break;
      window_->placeMarkerAction()->trigger();
    }
    QCOMPARE(window_->document()->regrouped()->markers.size(), before + 1);
    const plumb::PackMarker& marker = window_->document()->regrouped()->markers.back();
    QCOMPARE(QString::fromStdString(marker.id), QStringLiteral("M01"));
    screenshot(QStringLiteral("2f-marker"));
    window_->sectionAction()->trigger();
    // Undoable like the workspace edits, and printed on a sheet that names it.
    window_->undoStack()->undo();
    QCOMPARE(window_->document()->regrouped()->markers.size(), before);
    window_->undoStack()->redo();
    QCOMPARE(window_->document()->regrouped()->markers.size(), before + 1);
    window_->workspaces()->exportMarkerSheet(file(QStringLiteral("markers.pdf")));
    QVERIFY(waitFor(QStringLiteral("marker sheet")));
    QVERIFY(QFileInfo(file(QStringLiteral("markers.pdf"))).size() > 1000);
    window_->undoStack()->undo();
    QCOMPARE(window_->document()->regrouped()->markers.size(), before);
  }

  void cancelsAPackBuildAndWritesNothing() {
    dialogs_.setNextFileName(file(QStringLiteral("cancelled.plumbpack")));
    QSignalSpy spy(window_.get(), &MainWindow::taskFinished);
    QTest::mouseClick(window_->packPanel()->buildButton(), Qt::LeftButton);
    QTRY_VERIFY(window_->packPanel()->cancelButton()->isEnabled());
    QTest::mouseClick(window_->packPanel()->cancelButton(), Qt::LeftButton);
    QVERIFY(spy.wait(120000));
    QCOMPARE(spy.at(0).at(1).toString(), QStringLiteral("cancelled"));
    QVERIFY(!QFileInfo::exists(file(QStringLiteral("cancelled.plumbpack"))));
    QCOMPARE(window_->document()->packPath(), file(QStringLiteral("gui.plumbpack")));
  }
};

// The review of a recorded session: heatmap, histogram, table, timeline, nudges, aligning by
// hand, the reports.
class ReviewWorkflow : public StudioWorkflow {
  Q_OBJECT

 protected:
  void openSite() override { openSitePack(); }

 private slots:
  void reviewsARecordedSessionAndExportsTheReports() {
    // The tolerance presets offered are the engine's built-in ones, the first chosen.
    const std::vector<std::string> presets = plumb::builtInTolerancePresets();
    auto* tolerances = window_->reviewPanel()->findChild<QComboBox*>();
    QCOMPARE(tolerances->count(), int(presets.size()));
    for (int i = 0; i < tolerances->count(); ++i)
      QCOMPARE(tolerances->itemData(i).toString().toStdString(), presets[std::size_t(i)]);
    QCOMPARE(window_->reviewPanel()->tolerancePreset().toStdString(), presets.front());
    // The session recorded on a site with clutter (SiteFixture), copied: reviews write to its log.
    QVERIFY(copyFolder(site(QStringLiteral("session")), file(QStringLiteral("session"))));
    {
      StallMeter stalls;
      window_->reviews()->openSession(file(QStringLiteral("session")));
      QVERIFY(waitFor(QStringLiteral("review")));
      std::printf("longest event-loop stall while reviewing: %lld ms\n", stalls.longestMs());
    }
    // The camera frames the reviewed room (compared below with the whole site's view).
    screenshot(QStringLiteral("3-review"));
    const double framed = heatmapWidthShare(window_->sceneView()->snapshot());
    // The histogram counts what the reports count: points on elements, and apart from them
    // the clutter's points, which have no element (never 0 mm).
    const plumb::DeviationBins& bins = window_->reviewPanel()->histogram()->bins();
    std::size_t onElements = 0, withoutElement = 0;
    for (const plumb::PointDeviation& d : window_->document()->review()->deviations)
      (d.element == plumb::kNoElement ? withoutElement : onElements) += 1;
    std::printf("review: %zu points on elements, %zu with no element\n", onElements,
                withoutElement);
    QVERIFY(withoutElement > 0);
    QCOMPARE(bins.withoutElement, withoutElement);
    QCOMPARE(bins.binned() + bins.beyond, onElements);
    QTableView* table = window_->reviewPanel()->table();
    QVERIFY(table->model()->rowCount() > 3);
    // The table has rows to read in the Review dock of a 1400 x 900 window.
    const int rowsShown =
        table->viewport()->height() / table->verticalHeader()->defaultSectionSize();
    std::printf("review table: %d rows shown, %d px wide; the dock is %d x %d px\n", rowsShown,
                table->width(), window_->reviewPanel()->width(), window_->reviewPanel()->height());
    QVERIFY2(rowsShown >= 4, "the element table shows fewer than four rows");
    // Sorted by median deviation, largest first, as a click on the header does.
    table->sortByColumn(4, Qt::DescendingOrder);
    const auto median = [&](int row) { return table->model()->index(row, 4).data().toDouble(); };
    for (int row = 1; row < table->model()->rowCount(); ++row)
      QVERIFY(median(row - 1) >= median(row));
    // A click on a row flies to the element and selects it in the tree.
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier,
                      table->visualRect(table->model()->index(0, 0)).center());
    QTRY_VERIFY(window_->modelTree()->selectedElement() >= 0);
    window_->sceneView()->resetCamera();
    screenshot(QStringLiteral("3a-review-site"));
    const QImage heatmap = window_->sceneView()->snapshot();
    const int coloured = heatmapPixels(heatmap);
    const double site = heatmapWidthShare(heatmap);
    std::printf(
        "review view: %d sampled pixels on the deviation colour scale; the heatmap spans "
        "%.2f of the width with the room framed, %.2f with the whole site\n",
        coloured, framed, site);
    QVERIFY2(coloured > 200, "no heatmap colours in the review view");
    QVERIFY2(framed > 0.5 && framed > 1.5 * site, "the review does not frame the reviewed room");
    const QImage histogram = window_->reviewPanel()->histogram()->grab().toImage();
    histogram.save(QDir(artifacts_).filePath(QStringLiteral("3-review-histogram.png")));
    QVERIFY2(heatmapPixels(histogram) > 20, "the histogram has no bars");

    // The timeline: the frustum and what the headset saw at a frame.
    QSlider* timeline = window_->reviewPanel()->timeline();
    QVERIFY(timeline->isEnabled());
    QVERIFY(timeline->maximum() > 10);
    const QImage before = window_->sceneView()->snapshot();
    timeline->setValue(timeline->maximum() / 2);
    screenshot(QStringLiteral("3b-timeline"));
    QVERIFY2(window_->width() <= 1400, "the review widened the window");
    QVERIFY(window_->sceneView()->snapshot() != before);

    // Manual alignment: two nudges of 1 cm along x, applied, move the pose by 2 cm and are
    // recorded in the session's log; Re-register goes back to the engine's pose.
    const Eigen::Matrix4d engine = window_->document()->reviewPose();
    // Live feedback: at the pose as registered it is the engine's own fitness and RMSE; a
    // turn of 3 degrees makes both worse; turned back, they are as before.
    const std::optional<plumb::Fitness> registered = window_->reviews()->liveAlignment();
    QVERIFY(registered.has_value());
    const plumb::RegistrationResult& result =
        window_->document()->review()->registration.registration.result;
    QVERIFY2(std::abs(registered->share - result.fitness) < 0.002 &&
                 std::abs(registered->rmse - result.inlierRmse) < 0.0005,
             qPrintable(QStringLiteral("live %1 / %2 m, engine %3 / %4 m")
                            .arg(registered->share)
                            .arg(registered->rmse)
                            .arg(result.fitness)
                            .arg(result.inlierRmse)));
    for (int i = 0; i < 30; ++i) window_->reviewPanel()->nudge(3, +1);
    const std::optional<plumb::Fitness> turned = window_->reviews()->liveAlignment();
    QVERIFY(window_->reviewPanel()->alignmentFeedback().contains(QStringLiteral("fitness")));
    std::printf(
        "live alignment: fitness %.3f, RMSE %.1f mm as registered; %.3f, %.1f mm turned "
        "3 degrees\n",
        registered->share, registered->rmse * 1000, turned->share, turned->rmse * 1000);
    QVERIFY(turned->share < registered->share - 0.05);
    QVERIFY(turned->tightShare < registered->tightShare);
    for (int i = 0; i < 30; ++i) window_->reviewPanel()->nudge(3, -1);
    QVERIFY(std::abs(window_->reviews()->liveAlignment()->share - registered->share) < 1e-6);
    window_->reviewPanel()->nudge(0, +1);
    window_->reviewPanel()->nudge(0, +1);
    QTest::mouseClick(window_->reviewPanel()->applyNudgeButton(), Qt::LeftButton);
    QVERIFY(waitFor(QStringLiteral("nudged review")));
    const Eigen::Vector3d moved =
        window_->document()->reviewPose().topRightCorner<3, 1>() - engine.topRightCorner<3, 1>();
    QVERIFY2(
        std::abs(moved.x() - 0.02) < 1e-9 && moved.tail<2>().norm() < 1e-9,
        qPrintable(QStringLiteral("moved %1 %2 %3").arg(moved.x()).arg(moved.y()).arg(moved.z())));
    const plumb::SessionLog log =
        plumb::readSessionLog(file(QStringLiteral("session/plumb-session.log")).toStdString());
    QCOMPARE(QString::fromStdString(log.records.back().value("method", "")),
             QStringLiteral("manual"));
    window_->reviews()->openSession(file(QStringLiteral("session")));
    QVERIFY(waitFor(QStringLiteral("re-registered review")));
    QVERIFY((window_->document()->reviewPose() - engine).norm() < 1e-3);

    // Aligning by hand from scratch (as when the engine cannot register): the room picked in
    // the Pack dock, the scan set level in it, the live feedback measured against that room,
    // and nudges change it.
    const int room = window_->document()->review()->registration.registration.result.workspace;
    window_->packPanel()->workspaces()->setCurrentRow(room);
    window_->reviews()->alignInRoom(room);
    QVERIFY(waitFor(QStringLiteral("aligned by hand")));
    QCOMPARE(window_->document()
                 ->review()
                 ->registration.summary.value(QStringLiteral("method"))
                 .toString(),
             QStringLiteral("manual"));
    QCOMPARE(window_->document()->review()->registration.registration.result.workspace, room);
    const std::optional<plumb::Fitness> placed = window_->reviews()->liveAlignment();
    QVERIFY(placed.has_value());
    window_->reviewPanel()->nudge(0, +1);
    QVERIFY(window_->reviews()->liveAlignment()->share != placed->share ||
            window_->reviews()->liveAlignment()->rmse != placed->rmse);
    std::printf("aligned by hand in room %d: fitness %.3f at the room's middle, before nudging\n",
                room, placed->share);
    window_->reviews()->openSession(file(QStringLiteral("session")));
    QVERIFY(waitFor(QStringLiteral("re-registered review again")));

    for (const char* name : {"review.pdf", "elements.csv", "issues.bcf", "deviation.ply"}) {
      window_->reviews()->exportReport(file(QString::fromLatin1(name)));
      QVERIFY(waitFor(QString::fromLatin1(name)));
      QVERIFY2(QFileInfo(file(QString::fromLatin1(name))).size() > 100, name);
    }
    // The Topics dock lists a BCF's topics with their elements and rooms; a row flies to its
    // element. The archive: one topic on the element the review saw best, as a tracker has it.
    const plumb::Model& model = window_->document()->review()->model;
    const std::vector<plumb::ElementReview>& judged = window_->document()->review()->elements;
    std::size_t best = 0;
    for (std::size_t e = 0; e < judged.size(); ++e)
      if (judged[e].observedAreaM2 > judged[best].observedAreaM2) best = e;
    plumb::BcfTopic topic;
    topic.guid = plumb::stableUuid("studio topic");
    topic.viewpointGuid = plumb::stableUuid("studio topic viewpoint");
    topic.title = "Check " + model.elements[best].name;
    topic.topicType = "Issue";
    topic.topicStatus = "Open";
    topic.author = "coordinator@example.com";
    topic.creationDate = "2026-12-18T10:00:00Z";
    topic.ifcGuids = {model.elements[best].globalId};
    topic.camera = plumb::BcfCamera{};
    const QString archive = file(QStringLiteral("site-topics.bcf"));
    plumb::writeBcf(archive.toStdString(), {plumb::stableUuid("studio"), "Lab", ""}, {topic},
                    plumb::BcfVersion::V2_1);
    assignAsATracker(archive, topic.guid, QStringLiteral("contractor@example.com"));
    window_->reviews()->openTopics(archive);
    QTableWidget* topics = window_->parts().topics->table();
    QCOMPARE(topics->rowCount(), 1);
    QCOMPARE(topics->item(0, 1)->text().toStdString(), topic.title);
    QCOMPARE(topics->item(0, 2)->text().toStdString(), model.elements[best].name);
    QVERIFY2(!topics->item(0, 3)->text().isEmpty(), "no room for the topic's element");
    QCOMPARE(topics->item(0, 4)->text(), QStringLiteral("contractor@example.com"));
    window_->modelTree()->selectElement(-1);
    QTest::mouseClick(topics->viewport(), Qt::LeftButton, Qt::NoModifier,
                      topics->visualItemRect(topics->item(0, 0)).center());
    QTRY_COMPARE(window_->modelTree()->selectedElement(), int(best));
    screenshot(QStringLiteral("3c-topics"));
    updatesTheTopicsFromTheReview(archive);
    QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join(QLatin1Char('\n'))));
  }
};

// The Devices dock against the emulated headset: add it, push the pack, pull a session, delete it.
class DevicesWorkflow : public StudioWorkflow {
  Q_OBJECT

 protected:
  void openSite() override { openSitePack(); }

 private slots:
  void pushesThePackAndPullsASessionThroughTheDevicesDock() {
    // The emulated headset, on loopback, with its own storage and a device list of the test's.
    qputenv("PLUMB_CONFIG_DIR", file(QStringLiteral("config")).toLocal8Bit());
    QFile secret(file(QStringLiteral("password")));
    QVERIFY(secret.open(QIODevice::WriteOnly));
    secret.write("s3cret\n");
    secret.close();
    QProcess headset;
    headset.setProcessChannelMode(QProcess::MergedChannels);
    headset.start(QStringLiteral(PLUMB_HEADSET),
                  {QStringLiteral("--root"), file(QStringLiteral("device")),
                   QStringLiteral("--user"), QStringLiteral("coordinator"),
                   QStringLiteral("--password-file"), file(QStringLiteral("password")),
                   QStringLiteral("--scene"), site(QStringLiteral("site/model.glb"))});
    QString url, fingerprint;
    QElapsedTimer waited;
    waited.start();
    QByteArray out;
    while (url.isEmpty() && waited.elapsed() < 20000) {
      headset.waitForReadyRead(200);
      out += headset.readAll();
      for (const QString& line : QString::fromUtf8(out).split(QLatin1Char('\n'))) {
        if (line.contains(QLatin1String("SHA-256 ")))
          fingerprint = line.section(QStringLiteral("SHA-256 "), 1).trimmed();
        if (line.startsWith(QLatin1String("listening on https://"))) url = line.mid(13).trimmed();
      }
    }
    QVERIFY2(!url.isEmpty(), out.constData());

    dialogs_.setNextDevice({QStringLiteral("hl2"), url, QStringLiteral("coordinator")});
    dialogs_.setNextPassword(QStringLiteral("s3cret"));
    dialogs_.setNextAnswer(true);  // trust the certificate shown
    window_->devices()->addDevice();
    QVERIFY(waitFor(QStringLiteral("add device")));
    QCOMPARE(window_->devicesPanel()->currentDevice(), QStringLiteral("hl2"));
    QCOMPARE(plumb::device::findProfile(QStringLiteral("hl2"))->fingerprint, fingerprint);

    window_->devices()->pushToDevice();
    QVERIFY(waitFor(QStringLiteral("push")));
    // A session recorded on the headset (the emulator's scripted session), then listed.
    {
      plumb::device::PortalClient client(*plumb::device::findProfile(QStringLiteral("hl2")),
                                         QStringLiteral("s3cret"), nullptr);
      QVERIFY(plumb::device::recordScriptedSession(client, 1, 1)
                  .value(QStringLiteral("recorded"))
                  .toBool());
    }
    window_->devices()->refreshSessions();
    QVERIFY(waitFor(QStringLiteral("sessions")));
    QCOMPARE(window_->devicesPanel()->sessions()->topLevelItemCount(), 1);
    const QString session = window_->devicesPanel()->selectedSession();
    QDir().mkpath(file(QStringLiteral("pulled")));
    window_->devices()->pullFromDevice(session, file(QStringLiteral("pulled")));
    QVERIFY(waitFor(QStringLiteral("pull")));
    QVERIFY(QFileInfo::exists(
        file(QStringLiteral("pulled/") + session + QStringLiteral("/plumb-session.log"))));
    window_->devicesPanel()->parentWidget()->raise();
    screenshot(QStringLiteral("4-devices"));
    dialogs_.setNextAnswer(true);  // confirm the deletion
    window_->devices()->deleteFromDevice(session);
    QVERIFY(waitFor(QStringLiteral("delete")));
    QVERIFY(waitFor(QStringLiteral("sessions after delete")));
    QCOMPARE(window_->devicesPanel()->sessions()->topLevelItemCount(), 0);
    headset.terminate();
    headset.waitForFinished(10000);
    QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join(QLatin1Char('\n'))));
  }
};

// The project file: what it saves (never a password), and the same site when reopened.
class ProjectWorkflow : public StudioWorkflow {
  Q_OBJECT

 protected:
  void openSite() override { openSitePack(); }

 private slots:
  void savesAndReopensTheProject() {
    // A session reviewed, a headset known (its password given, in memory only), probes 0.6 m.
    qputenv("PLUMB_CONFIG_DIR", file(QStringLiteral("config")).toLocal8Bit());
    plumb::device::saveProfile(
        {QStringLiteral("hl2"), QStringLiteral("https://127.0.0.1:1"), QStringLiteral("me"), {}});
    window_->document()->setDevicePassword(QStringLiteral("hl2"), QStringLiteral("s3cret"));
    window_->packPanel()->field(QStringLiteral("probe"))->setValue(0.6);
    QVERIFY(copyFolder(site(QStringLiteral("session")), file(QStringLiteral("session"))));
    window_->reviews()->openSession(file(QStringLiteral("session")));
    QVERIFY(waitFor(QStringLiteral("review")));
    window_->reviews()->openSession(
        file(QStringLiteral("session")));  // reviewed twice, listed once
    QVERIFY(waitFor(QStringLiteral("review again")));
    const QString project = file(QStringLiteral("site.plumbsite"));
    window_->saveProject(project);
    QVERIFY(QFileInfo::exists(project));
    QFile saved(project);
    QVERIFY(saved.open(QIODevice::ReadOnly));
    const QByteArray text = saved.readAll();
    QVERIFY(!text.contains("s3cret"));
    QVERIFY(text.contains("hl2"));
    // The session reviewed before is recorded, once, relative to the project.
    const QJsonArray sessions =
        QJsonDocument::fromJson(text).object().value(QStringLiteral("sessions")).toArray();
    QCOMPARE(sessions.size(), 1);
    QCOMPARE(sessions.at(0).toString(), QStringLiteral("session"));
    window_->packPanel()->field(QStringLiteral("probe"))->setValue(0.5);
    window_->openProject(project);
    QVERIFY(waitFor(QStringLiteral("reopen project")));
    QCOMPARE(window_->packPanel()->field(QStringLiteral("probe"))->value(), 0.6);
    QCOMPARE(window_->document()->packPath(), site(QStringLiteral("site.plumbpack")));
    QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join(QLatin1Char('\n'))));
  }
};

// The demo folder `plumb demo` writes: opened ready to review; without one, how to make one.
class DemoWorkflow : public StudioWorkflow {
  Q_OBJECT

 protected:
  void openSite() override {}  // it opens what it needs itself

 private slots:
  void opensTheDemoFolderReadyToReview() {
    // The layout `plumb demo` writes: site/model.glb, site.plumbpack, session/.
    const QString demo = file(QStringLiteral("demo"));
    QDir().mkpath(demo + QStringLiteral("/site"));
    QVERIFY(QFile::copy(site(QStringLiteral("site/model.glb")),
                        demo + QStringLiteral("/site/model.glb")));
    QVERIFY(QFile::copy(site(QStringLiteral("site.plumbpack")),
                        demo + QStringLiteral("/site.plumbpack")));
    QVERIFY(copyFolder(site(QStringLiteral("session")), demo + QStringLiteral("/session")));
    // No demo there yet: a dialog says how to make one.
    window_->openDemo(file(QStringLiteral("no-demo")));
    QVERIFY(!errors_.isEmpty());
    QVERIFY2(errors_.last().contains(QStringLiteral("plumb demo -o")), qPrintable(errors_.last()));
    errors_.clear();
    window_->openDemo(demo);
    QVERIFY(waitFor(QStringLiteral("demo model")));
    QVERIFY(waitFor(QStringLiteral("demo pack")));
    QVERIFY(waitFor(QStringLiteral("demo review")));
    // The demo pack's workspaces are listed, as after opening the pack by hand.
    const plumb::Pack pack =
        plumb::readPackFile((demo + QStringLiteral("/site.plumbpack")).toStdString());
    QCOMPARE(window_->packPanel()->workspaces()->count(), int(pack.workspaces.size()));
    QVERIFY(window_->reviewPanel()->table()->model()->rowCount() > 3);
    QCOMPARE(window_->document()->packPath(), demo + QStringLiteral("/site.plumbpack"));
  }
};

// The window itself: bad input gets a dialog, languages, the About box.
class ShellWorkflow : public StudioWorkflow {
  Q_OBJECT

 protected:
  void openSite() override {}  // it opens what it needs itself

 private slots:
  void refusesBadInputWithADialogNotACrash() {
    QFile broken(file(QStringLiteral("broken.glb")));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write("glTF not really");
    broken.close();
    window_->openModel(file(QStringLiteral("broken.glb")));
    QVERIFY(!waitFor(QStringLiteral("broken model")));
    QVERIFY(!errors_.isEmpty());
    QVERIFY(errors_.last().contains(QStringLiteral("broken.glb")));
    errors_.clear();
  }

  void switchesTheLanguageForTheNextStart() {
    // Tools > Language > Deutsch stores the setting; a window made with the setting's
    // language installed (as Plumb Studio starts) speaks German; back to English.
    auto* german = window_->findChild<QAction*>(QStringLiteral("language-de"));
    QVERIFY(german);
    german->trigger();
    QCOMPARE(plumb::studio::languageSetting(), QStringLiteral("de"));
    {
      plumb::studio::Language language;
      QVERIFY(language.install(plumb::studio::languageSetting()));
      MainWindow restarted(std::make_unique<PresetDialogs>(&dialogs_, &errors_));
      const QString file = restarted.menuBar()->actions().at(0)->text();
      QCOMPARE(file, QStringLiteral("&Datei"));
      QVERIFY(restarted.packPanel()->buildButton()->text() != QStringLiteral("Build pack..."));
    }
    window_->findChild<QAction*>(QStringLiteral("language-en"))->trigger();
    QCOMPARE(plumb::studio::languageSetting(), QStringLiteral("en"));
    MainWindow english(std::make_unique<PresetDialogs>(&dialogs_, &errors_));
    QCOMPARE(english.menuBar()->actions().at(0)->text(), QStringLiteral("&File"));
  }

  void aboutNamesTheVersions() {
    const QString text = window_->aboutText();
    for (const char* library : {"Qt 5.15", "VTK 9", "Eigen 3.4", "Embree 3", "assimp 5"})
      QVERIFY2(text.contains(QLatin1String(library)), qPrintable(text));
  }

  void engineErrorsAreWordedInTheInterfaceLanguage() {
    QTranslator german;
    QVERIFY(german.load(QStringLiteral(":/translations/plumb_de")));
    QCoreApplication::installTranslator(&german);
    const QString text = plumb::userMessage(
        plumb::Error(plumb::ErrorCode::FileNotFound, "site.ifc", "no such file"));
    QCoreApplication::removeTranslator(&german);
    QVERIFY2(!text.startsWith(QLatin1String("Cannot open")), qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("site.ifc")), qPrintable(text));
  }

  void translationsAreBuiltIn() {
    for (const char* code : {"es", "de"}) {
      QTranslator translator;
      QVERIFY(translator.load(QStringLiteral(":/translations/plumb_") + QString::fromLatin1(code)));
      const QString file = translator.translate("plumb::studio::MainWindow", "&File");
      QVERIFY2(!file.isEmpty() && file != QLatin1String("&File"), code);
    }
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // settings of its own, not the user's
  QSettings().clear();
  QString problem;
  if (!SiteFixture::make(&problem)) {
    std::fprintf(stderr, "the site for the workflows could not be made: %s\n", qPrintable(problem));
    return 1;
  }
  int failed = 0;
  const auto run = [&](QObject&& workflow) { failed += QTest::qExec(&workflow, argc, argv); };
  run(ModelWorkflow());
  run(PackWorkflow());
  run(ReviewWorkflow());
  run(DevicesWorkflow());
  run(ProjectWorkflow());
  run(DemoWorkflow());
  run(ShellWorkflow());
  return failed == 0 ? 0 : 1;
}

#include "StudioTest.moc"
