// The main window's side of the pack's workspaces: the live preview of the preparation's
// layout, the workspace list and its edits (rename, leave out, merge, split) through the undo
// stack, the inner-shell preview, and writing the edited pack. The work is app/core's
// (WorkspaceEdits) and the engine's (SitePreparer), on a worker thread.

#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QUndoStack>

#include "core/PackMarkers.h"
#include "desktop/pack/PackWriter.h"
#include "desktop/prep/SitePreparer.h"
#include "headset/pack/PackReader.h"
#include "report/MarkerSheet.h"
#include "studio/Dialogs.h"
#include "studio/MainWindow.h"
#include "studio/PackPanel.h"
#include "studio/SceneView.h"
#include "studio/document/SiteDocument.h"

namespace plumb::studio {
namespace {

/// One change of the workspaces, undoable: it swaps the edits (and the regrouped pack they
/// make) before and after.
class EditWorkspacesCommand : public QUndoCommand {
 public:
  using State = std::pair<WorkspaceEdits, std::shared_ptr<const Pack>>;
  EditWorkspacesCommand(const QString& text, State before, State after,
                        std::function<void(const State&)> apply)
      : QUndoCommand(text),
        before_(std::move(before)),
        after_(std::move(after)),
        apply_(std::move(apply)) {}
  void undo() override { apply_(before_); }
  void redo() override { apply_(after_); }

 private:
  State before_, after_;
  std::function<void(const State&)> apply_;
};

/// At most this many sight lines are drawn (every n-th of the visible ones beyond it).
constexpr std::size_t kMaxSightLinesDrawn = 5000;

}  // namespace

std::shared_ptr<SitePreparer> MainWindow::makePreparer(std::shared_ptr<const Model> model) {
  // The preparer refers to the model: it keeps it alive.
  return std::shared_ptr<SitePreparer>(new SitePreparer(*model),
                                       [model](SitePreparer* preparer) { delete preparer; });
}

void MainWindow::previewWorkspaces() {
  if (!document_->model() || !document_->preparer() || busy()) return;
  PackParameters parameters;
  try {
    parameters = pack_->parameters();
  } catch (const Error& e) {
    dialogs_->error(this, tr("Invalid parameter"), QString::fromStdString(e.detail()));
    return;
  }
  struct Preview {
    std::vector<Vec3f> cells, probes, sightLines;
    float cellM = 0;
    std::vector<int> workspace;
    std::size_t workspaces = 0, probesTotal = 0, linesVisible = 0, linesTested = 0;
    PreparationReuse reuse;
  };
  auto preview = std::make_shared<Preview>();
  const auto preparer = document_->preparer();
  runTask(
      tr("Previewing the workspaces"),
      [preview, preparer, parameters](const Progress& progress) {
        const WorkspaceLayout& layout = preparer->layout(parameters, progress);
        Preview& p = *preview;
        p.reuse = preparer->lastReuse();
        p.cells = layout.probes.keptCellCorners;
        p.cellM = layout.probes.cellM;
        for (std::size_t i = 0; i < layout.probes.positions.size(); ++i) {
          if (layout.workspaceOfProbe[i] < 0) continue;
          p.probes.push_back(layout.probes.positions[i]);
          p.workspace.push_back(layout.workspaceOfProbe[i]);
        }
        p.probesTotal = layout.probes.positions.size();
        p.workspaces = std::size_t(layout.workspaceCount);
        p.linesTested = layout.visibility.tested.size();
        p.linesVisible = layout.visibility.visibleCount();
        const std::size_t every = std::max<std::size_t>(1, p.linesVisible / kMaxSightLinesDrawn);
        std::size_t k = 0;
        for (const SightLine& line : layout.visibility.tested) {
          if (!line.visible || k++ % every) continue;
          p.sightLines.push_back(layout.probes.positions[layout.standing[line.a]]);
          p.sightLines.push_back(layout.probes.positions[layout.standing[line.b]]);
        }
      },
      [this, preview] {
        const Preview& p = *preview;
        scene_->showProbes(p.probes, p.workspace);
        scene_->showLayout(p.cells, p.cellM, p.sightLines);
        pack_->setSummary(
            tr("Preview: %1 cells kept, %2 of %3 probes in %4 workspaces, %5 of %6 sight lines "
               "visible (%7).")
                .arg(p.cells.size())
                .arg(p.probes.size())
                .arg(p.probesTotal)
                .arg(p.workspaces)
                .arg(p.linesVisible)
                .arg(p.linesTested)
                .arg(p.reuse.visibility ? tr("probes and sight lines reused")
                     : p.reuse.probes   ? tr("probes reused, sight lines tested again")
                                        : tr("all computed")));
      });
}

void MainWindow::setPack(std::shared_ptr<const Pack> pack) {
  document_->setPack(std::move(pack));
  undo_->clear();
  showWorkspaces();
}

void MainWindow::showWorkspaces() {
  QStringList names;
  QVector<bool> included;
  for (std::size_t i = 0; document_->regrouped() && i < document_->regrouped()->workspaces.size();
       ++i) {
    const PackWorkspace& w = document_->regrouped()->workspaces[i];
    const auto renamed = document_->edits().names.find(int(i));
    QString name = QString::fromStdString(
        renamed != document_->edits().names.end() ? renamed->second : w.name);
    if (renamed == document_->edits().names.end() && !w.spaces.empty())
      name +=
          QStringLiteral(" (") + QString::fromStdString(w.spaces.front().name) + QLatin1Char(')');
    names << name;
    included << (document_->edits().excluded.count(int(i)) == 0);
  }
  pack_->setWorkspaces(names, included);
  pack_->setRegroupingPossible(document_->canRegroup());
  pack_->writeEditsButton()->setEnabled((!document_->edits().empty() || markersEdited()) &&
                                        !document_->packPath().isEmpty());
  showMarkers();
  updateActions();
}

bool MainWindow::markersEdited() const {
  if (!document_->regrouped() || !document_->pack()) return false;
  const std::vector<PackMarker>& a = document_->regrouped()->markers;
  const std::vector<PackMarker>& b = document_->pack()->markers;
  if (a.size() != b.size()) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].id != b[i].id || a[i].T_bim_from_marker != b[i].T_bim_from_marker) return true;
  return false;
}

void MainWindow::showMarkers() {
  std::vector<std::array<Vec3f, 4>> squares;
  if (document_->regrouped() && document_->model())
    for (const PackMarker& m : document_->regrouped()->markers) {
      std::array<Vec3f, 4> square;
      const std::array<Vec3d, 4> corners = m.cornersBim();
      for (std::size_t k = 0; k < 4; ++k)
        square[k] = (corners[k] - document_->model()->origin).cast<float>();
      squares.push_back(square);
    }
  scene_->showMarkers(squares);
}

void MainWindow::placeMarkerAt(int element, const Vec3d& pointMesh) {
  if (!document_->regrouped() || !document_->model() || element < 0 ||
      std::size_t(element) >= document_->model()->elements.size())
    return;
  const QString id = QString::fromStdString(nextMarkerId(document_->regrouped()->markers));
  MarkerRequest request;
  request.id = id.toStdString();
  request.elementGlobalId = document_->model()->elements[std::size_t(element)].globalId;
  request.atBim = pointMesh + document_->model()->origin;
  request.sizeM = markerSize_->value();
  auto placed = std::make_shared<Pack>(*document_->regrouped());
  try {
    placed->markers.push_back(placeMarker(*placed, request));
  } catch (const Error& e) {
    dialogs_->error(this, tr("Place a marker"),
                    tr("%1\n\nClick a flat part of a wall or floor that the pack's rooms see, "
                       "away from corners and openings.")
                        .arg(QString::fromStdString(e.detail())));
    return;
  }
  const std::string advice = markerSizeAdvice(request.sizeM);
  pushWorkspaceEdit(tr("Place marker %1").arg(id), document_->edits(), placed);
  status_->setText(
      tr("Marker %1 placed on %2.")
          .arg(id,
               QString::fromStdString(document_->model()->elements[std::size_t(element)].name)) +
      (advice.empty() ? QString() : QStringLiteral(" ") + QString::fromStdString(advice)));
}

void MainWindow::exportMarkerSheet(const QString& path) {
  if (!document_->regrouped()) return;
  auto edited =
      std::make_shared<Pack>(renameAndExclude(*document_->regrouped(), document_->edits()));
  const std::string file = path.toStdString();
  runTask(
      tr("Writing the marker sheet %1").arg(QFileInfo(path).fileName()),
      [edited, file](const Progress&) { writeMarkerSheet(file, *edited); },
      [this, path] { status_->setText(tr("Marker sheet written to %1.").arg(path)); });
}

void MainWindow::editWorkspaces(const QString& text, const WorkspaceEdits& edits) {
  if (!document_->regrouped()) return;
  try {
    renameAndExclude(*document_->regrouped(),
                     edits);  // refuses an impossible edit before it is made
  } catch (const Error& e) {
    dialogs_->error(this, tr("Workspaces"), QString::fromStdString(e.detail()));
    showWorkspaces();
    return;
  }
  pushWorkspaceEdit(text, edits, document_->regrouped());
}

void MainWindow::pushWorkspaceEdit(const QString& text, const WorkspaceEdits& edits,
                                   std::shared_ptr<const Pack> regrouped) {
  undo_->push(new EditWorkspacesCommand(text, {document_->edits(), document_->regrouped()},
                                        {edits, std::move(regrouped)},
                                        [this](const EditWorkspacesCommand::State& state) {
                                          document_->setEdits(state.first, state.second);
                                          showWorkspaces();
                                        }));
}

void MainWindow::regroupWorkspaces(const WorkspaceRegrouping& step) {
  if (!document_->regrouped() || !document_->canRegroup()) return;
  WorkspaceEdits next;
  try {
    next = withRegrouping(document_->edits(), step, int(document_->regrouped()->workspaces.size()));
  } catch (const Error& e) {
    dialogs_->error(this, tr("Workspaces"), QString::fromStdString(e.detail()));
    return;
  }
  const QString text =
      step.kind == WorkspaceRegrouping::Kind::Merge
          ? tr("Merge workspaces %1 and %2").arg(step.first + 1).arg(step.second + 1)
          : tr("Split workspace %1").arg(step.first + 1);
  auto result = std::make_shared<Pack>();
  auto reuse = std::make_shared<PreparationReuse>();
  const auto source = document_->regrouped();
  const auto preparer = document_->preparer();
  runTask(
      text,
      [result, reuse, source, preparer, step](const Progress& progress) {
        // From the workspaces as they are now: only the ones this step changes are rebuilt.
        *result = plumb::regroupWorkspaces(*source, {step}, *preparer, progress);
        *reuse = preparer->lastReuse();
      },
      [this, result, reuse, next, text] {
        pushWorkspaceEdit(text, next, result);
        pack_->setSummary(tr("%1: %2 workspaces; %3 rebuilt, %4 shell rays cast anew for %5 "
                             "probes (%6 probes reused).")
                              .arg(text)
                              .arg(result->workspaces.size())
                              .arg(reuse->workspacesBuilt)
                              .arg(reuse->shellProbesCast * std::size_t(result->parameters.rays))
                              .arg(reuse->shellProbesCast)
                              .arg(reuse->shellProbesReused));
      });
}

void MainWindow::applyProjectEdits(const WorkspaceEdits& edits) {
  if (!document_->pack() || edits.empty()) return;
  if (edits.regroupings.empty()) {
    editWorkspaces(tr("Edits of the project"), edits);
    return;
  }
  if (!document_->canRegroup()) {
    dialogs_->error(this, tr("Workspaces"),
                    tr("The project merges or splits workspaces, which needs the model the pack "
                       "was prepared from. Open that model, then the project again."));
    return;
  }
  auto result = std::make_shared<Pack>();
  const auto source = document_->pack();
  const auto preparer = document_->preparer();
  runTask(
      tr("Applying the project's workspace edits"),
      [result, source, preparer, edits](const Progress& progress) {
        *result = plumb::regroupWorkspaces(*source, edits.regroupings, *preparer, progress);
        renameAndExclude(*result, edits);  // refuses names or exclusions out of range
      },
      [this, result, edits] { pushWorkspaceEdit(tr("Edits of the project"), edits, result); });
}

void MainWindow::writeEditedPack() {
  if (!document_->regrouped() || (document_->edits().empty() && !markersEdited()) ||
      document_->packPath().isEmpty())
    return;
  auto edited = std::make_shared<Pack>();
  const auto source = document_->regrouped();
  const WorkspaceEdits edits = document_->edits();
  const QString packPath = document_->packPath();
  const std::string path = packPath.toStdString();
  runTask(
      tr("Writing the pack with the edits"),
      [edited, source, edits, path](const Progress&) {
        writePackFile(renameAndExclude(*source, edits), path);
        *edited = readPackFile(path);  // what was written, verified
      },
      [this, edited, packPath] {
        setPack(edited);
        pack_->setSummary(tr("%1 workspaces written to %2 (SHA-256 %3).")
                              .arg(edited->workspaces.size())
                              .arg(packPath)
                              .arg(QString::fromStdString(edited->contentSha256).left(16)));
      });
}

void MainWindow::showShell(int workspace) {
  if (!document_->regrouped() || !document_->model() || workspace < 0 ||
      std::size_t(workspace) >= document_->regrouped()->workspaces.size())
    return;
  const PackWorkspace& w = document_->regrouped()->workspaces[std::size_t(workspace)];
  const int colouring = pack_->shellColouring();
  const PackLevel& level = w.levels[std::size_t(colouring == 3 ? 0 : colouring)];
  // Pack coordinates are relative to the pack's origin, the view's to the model's.
  const Vec3f shift = (document_->regrouped()->origin - document_->model()->origin).cast<float>();
  static const std::array<std::array<unsigned char, 3>, 3> levelColour = {
      {{90, 170, 255}, {255, 170, 60}, {240, 80, 80}}};
  std::vector<Vec3f> points;
  std::vector<std::array<unsigned char, 3>> colours;
  points.reserve(level.points.size());
  for (std::size_t i = 0; i < level.points.size(); ++i) {
    points.push_back(level.points[i] + shift);
    if (colouring == 3 && i < level.elements.size() &&
        level.elements[i] < document_->regrouped()->elements.size())
      colours.push_back(
          SceneView::typeColour(document_->regrouped()->elements[level.elements[i]].type));
    else
      colours.push_back(levelColour[std::size_t(colouring == 3 ? 0 : colouring)]);
  }
  scene_->showLayout({}, 0, {});  // the preview's cells and sight lines give way to the shell
  scene_->showColouredPoints(points, colours, 3);
  status_->setText(tr("%1: %2 points at %3 cm.")
                       .arg(QString::fromStdString(w.name))
                       .arg(points.size())
                       .arg(double(level.voxelM) * 100, 0, 'f', 1));
}

}  // namespace plumb::studio
