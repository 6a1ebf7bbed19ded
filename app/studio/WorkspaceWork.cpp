#include "studio/WorkspaceWork.h"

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
#include "studio/PackPanel.h"
#include "studio/SceneView.h"
#include "studio/TaskRunner.h"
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

WorkspaceWork::WorkspaceWork(const StudioParts& parts) : QObject(parts.window), parts_(parts) {
  connect(parts_.pack, &PackPanel::shellRequested, this, &WorkspaceWork::showShell);
  connect(parts_.pack, &PackPanel::renameRequested, this, [this](int index, const QString& name) {
    WorkspaceEdits next = parts_.document->edits();
    next.names[index] = name.toStdString();
    editWorkspaces(tr("Rename workspace to %1").arg(name), next);
  });
  connect(parts_.pack, &PackPanel::includeRequested, this, [this](int index, bool included) {
    WorkspaceEdits next = parts_.document->edits();
    if (included)
      next.excluded.erase(index);
    else
      next.excluded.insert(index);
    editWorkspaces(included ? tr("Include workspace") : tr("Leave out workspace"), next);
  });
  connect(parts_.pack, &PackPanel::writeEditsRequested, this, &WorkspaceWork::writeEditedPack);
  connect(parts_.pack, &PackPanel::previewRequested, this, &WorkspaceWork::previewWorkspaces);
  connect(parts_.pack, &PackPanel::mergeRequested, this, [this](int first, int second) {
    regroupWorkspaces({WorkspaceRegrouping::Kind::Merge, first, second});
  });
  connect(parts_.pack, &PackPanel::splitRequested, this, [this](int index) {
    regroupWorkspaces({WorkspaceRegrouping::Kind::Split, index, 0});
  });
}

void WorkspaceWork::previewWorkspaces() {
  if (!parts_.document->model() || !parts_.document->preparer() || parts_.tasks->busy()) return;
  PackParameters parameters;
  try {
    parameters = parts_.pack->parameters();
  } catch (const Error& e) {
    parts_.dialogs->error(parts_.window, tr("Invalid parameter"),
                          QString::fromStdString(e.detail()));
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
  const auto preparer = parts_.document->preparer();
  parts_.tasks->run(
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
        parts_.scene->showProbes(p.probes, p.workspace);
        parts_.scene->showLayout(p.cells, p.cellM, p.sightLines);
        parts_.pack->setSummary(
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

void WorkspaceWork::setPack(std::shared_ptr<const Pack> pack) {
  parts_.document->setPack(std::move(pack));
  parts_.undo->clear();
  showWorkspaces();
}

void WorkspaceWork::showWorkspaces() {
  QStringList names;
  QVector<bool> included;
  for (std::size_t i = 0;
       parts_.document->regrouped() && i < parts_.document->regrouped()->workspaces.size(); ++i) {
    const PackWorkspace& w = parts_.document->regrouped()->workspaces[i];
    const auto renamed = parts_.document->edits().names.find(int(i));
    QString name = QString::fromStdString(
        renamed != parts_.document->edits().names.end() ? renamed->second : w.name);
    if (renamed == parts_.document->edits().names.end() && !w.spaces.empty())
      name +=
          QStringLiteral(" (") + QString::fromStdString(w.spaces.front().name) + QLatin1Char(')');
    names << name;
    included << (parts_.document->edits().excluded.count(int(i)) == 0);
  }
  parts_.pack->setWorkspaces(names, included);
  parts_.pack->setRegroupingPossible(parts_.document->canRegroup());
  parts_.pack->writeEditsButton()->setEnabled(
      (!parts_.document->edits().empty() || markersEdited()) &&
      !parts_.document->packPath().isEmpty());
  showMarkers();
  emit workspacesChanged();
}

bool WorkspaceWork::markersEdited() const {
  if (!parts_.document->regrouped() || !parts_.document->pack()) return false;
  const std::vector<PackMarker>& a = parts_.document->regrouped()->markers;
  const std::vector<PackMarker>& b = parts_.document->pack()->markers;
  if (a.size() != b.size()) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].id != b[i].id || a[i].T_bim_from_marker != b[i].T_bim_from_marker) return true;
  return false;
}

void WorkspaceWork::showMarkers() {
  std::vector<std::array<Vec3f, 4>> squares;
  if (parts_.document->regrouped() && parts_.document->model())
    for (const PackMarker& m : parts_.document->regrouped()->markers) {
      std::array<Vec3f, 4> square;
      const std::array<Vec3d, 4> corners = m.cornersBim();
      for (std::size_t k = 0; k < 4; ++k)
        square[k] = (corners[k] - parts_.document->model()->origin).cast<float>();
      squares.push_back(square);
    }
  parts_.scene->showMarkers(squares);
}

void WorkspaceWork::placeMarkerAt(int element, const Vec3d& pointMesh, double sizeM) {
  if (!parts_.document->regrouped() || !parts_.document->model() || element < 0 ||
      std::size_t(element) >= parts_.document->model()->elements.size())
    return;
  const QString id = QString::fromStdString(nextMarkerId(parts_.document->regrouped()->markers));
  MarkerRequest request;
  request.id = id.toStdString();
  request.elementGlobalId = parts_.document->model()->elements[std::size_t(element)].globalId;
  request.atBim = pointMesh + parts_.document->model()->origin;
  request.sizeM = sizeM;
  auto placed = std::make_shared<Pack>(*parts_.document->regrouped());
  try {
    placed->markers.push_back(placeMarker(*placed, request));
  } catch (const Error& e) {
    parts_.dialogs->error(
        parts_.window, tr("Place a marker"),
        tr("%1\n\nClick a flat part of a wall or floor that the pack's rooms see, "
           "away from corners and openings.")
            .arg(QString::fromStdString(e.detail())));
    return;
  }
  const std::string advice = markerSizeAdvice(request.sizeM);
  pushWorkspaceEdit(tr("Place marker %1").arg(id), parts_.document->edits(), placed);
  parts_.status->setText(
      tr("Marker %1 placed on %2.")
          .arg(id, QString::fromStdString(
                       parts_.document->model()->elements[std::size_t(element)].name)) +
      (advice.empty() ? QString() : QStringLiteral(" ") + QString::fromStdString(advice)));
}

void WorkspaceWork::exportMarkerSheet(const QString& path) {
  if (!parts_.document->regrouped()) return;
  auto edited = std::make_shared<Pack>(
      renameAndExclude(*parts_.document->regrouped(), parts_.document->edits()));
  const std::string file = path.toStdString();
  parts_.tasks->run(
      tr("Writing the marker sheet %1").arg(QFileInfo(path).fileName()),
      [edited, file](const Progress&) { writeMarkerSheet(file, *edited); },
      [this, path] { parts_.status->setText(tr("Marker sheet written to %1.").arg(path)); });
}

void WorkspaceWork::editWorkspaces(const QString& text, const WorkspaceEdits& edits) {
  if (!parts_.document->regrouped()) return;
  try {
    renameAndExclude(*parts_.document->regrouped(),
                     edits);  // refuses an impossible edit before it is made
  } catch (const Error& e) {
    parts_.dialogs->error(parts_.window, tr("Workspaces"), QString::fromStdString(e.detail()));
    showWorkspaces();
    return;
  }
  pushWorkspaceEdit(text, edits, parts_.document->regrouped());
}

void WorkspaceWork::pushWorkspaceEdit(const QString& text, const WorkspaceEdits& edits,
                                      std::shared_ptr<const Pack> regrouped) {
  parts_.undo->push(new EditWorkspacesCommand(
      text, {parts_.document->edits(), parts_.document->regrouped()}, {edits, std::move(regrouped)},
      [this](const EditWorkspacesCommand::State& state) {
        parts_.document->setEdits(state.first, state.second);
        showWorkspaces();
      }));
}

void WorkspaceWork::regroupWorkspaces(const WorkspaceRegrouping& step) {
  if (!parts_.document->regrouped() || !parts_.document->canRegroup()) return;
  WorkspaceEdits next;
  try {
    next = withRegrouping(parts_.document->edits(), step,
                          int(parts_.document->regrouped()->workspaces.size()));
  } catch (const Error& e) {
    parts_.dialogs->error(parts_.window, tr("Workspaces"), QString::fromStdString(e.detail()));
    return;
  }
  const QString text =
      step.kind == WorkspaceRegrouping::Kind::Merge
          ? tr("Merge workspaces %1 and %2").arg(step.first + 1).arg(step.second + 1)
          : tr("Split workspace %1").arg(step.first + 1);
  auto result = std::make_shared<Pack>();
  auto reuse = std::make_shared<PreparationReuse>();
  const auto source = parts_.document->regrouped();
  const auto preparer = parts_.document->preparer();
  parts_.tasks->run(
      text,
      [result, reuse, source, preparer, step](const Progress& progress) {
        // From the workspaces as they are now: only the ones this step changes are rebuilt.
        *result = plumb::regroupWorkspaces(*source, {step}, *preparer, progress);
        *reuse = preparer->lastReuse();
      },
      [this, result, reuse, next, text] {
        pushWorkspaceEdit(text, next, result);
        parts_.pack->setSummary(
            tr("%1: %2 workspaces; %3 rebuilt, %4 shell rays cast anew for %5 "
               "probes (%6 probes reused).")
                .arg(text)
                .arg(result->workspaces.size())
                .arg(reuse->workspacesBuilt)
                .arg(reuse->shellProbesCast * std::size_t(result->parameters.rays))
                .arg(reuse->shellProbesCast)
                .arg(reuse->shellProbesReused));
      });
}

void WorkspaceWork::applyProjectEdits(const WorkspaceEdits& edits) {
  if (!parts_.document->pack() || edits.empty()) return;
  if (edits.regroupings.empty()) {
    editWorkspaces(tr("Edits of the project"), edits);
    return;
  }
  if (!parts_.document->canRegroup()) {
    parts_.dialogs->error(
        parts_.window, tr("Workspaces"),
        tr("The project merges or splits workspaces, which needs the model the pack "
           "was prepared from. Open that model, then the project again."));
    return;
  }
  auto result = std::make_shared<Pack>();
  const auto source = parts_.document->pack();
  const auto preparer = parts_.document->preparer();
  parts_.tasks->run(
      tr("Applying the project's workspace edits"),
      [result, source, preparer, edits](const Progress& progress) {
        *result = plumb::regroupWorkspaces(*source, edits.regroupings, *preparer, progress);
        renameAndExclude(*result, edits);  // refuses names or exclusions out of range
      },
      [this, result, edits] { pushWorkspaceEdit(tr("Edits of the project"), edits, result); });
}

void WorkspaceWork::writeEditedPack() {
  if (!parts_.document->regrouped() || (parts_.document->edits().empty() && !markersEdited()) ||
      parts_.document->packPath().isEmpty())
    return;
  auto edited = std::make_shared<Pack>();
  const auto source = parts_.document->regrouped();
  const WorkspaceEdits edits = parts_.document->edits();
  const QString packPath = parts_.document->packPath();
  const std::string path = packPath.toStdString();
  parts_.tasks->run(
      tr("Writing the pack with the edits"),
      [edited, source, edits, path](const Progress&) {
        writePackFile(renameAndExclude(*source, edits), path);
        *edited = readPackFile(path);  // what was written, verified
      },
      [this, edited, packPath] {
        setPack(edited);
        parts_.pack->setSummary(tr("%1 workspaces written to %2 (SHA-256 %3).")
                                    .arg(edited->workspaces.size())
                                    .arg(packPath)
                                    .arg(QString::fromStdString(edited->contentSha256).left(16)));
      });
}

void WorkspaceWork::showShell(int workspace) {
  if (!parts_.document->regrouped() || !parts_.document->model() || workspace < 0 ||
      std::size_t(workspace) >= parts_.document->regrouped()->workspaces.size())
    return;
  const PackWorkspace& w = parts_.document->regrouped()->workspaces[std::size_t(workspace)];
  const int colouring = parts_.pack->shellColouring();
  const PackLevel& level = w.levels[std::size_t(colouring == 3 ? 0 : colouring)];
  // Pack coordinates are relative to the pack's origin, the view's to the model's.
  const Vec3f shift =
      (parts_.document->regrouped()->origin - parts_.document->model()->origin).cast<float>();
  static const std::array<std::array<unsigned char, 3>, 3> levelColour = {
      {{90, 170, 255}, {255, 170, 60}, {240, 80, 80}}};
  std::vector<Vec3f> points;
  std::vector<std::array<unsigned char, 3>> colours;
  points.reserve(level.points.size());
  for (std::size_t i = 0; i < level.points.size(); ++i) {
    points.emplace_back(level.points[i] + shift);
    if (colouring == 3 && i < level.elements.size() &&
        level.elements[i] < parts_.document->regrouped()->elements.size())
      colours.push_back(
          SceneView::typeColour(parts_.document->regrouped()->elements[level.elements[i]].type));
    else
      colours.push_back(levelColour[std::size_t(colouring == 3 ? 0 : colouring)]);
  }
  parts_.scene->showLayout({}, 0, {});  // the preview's cells and sight lines give way to the shell
  parts_.scene->showColouredPoints(points, colours, 3);
  parts_.status->setText(tr("%1: %2 points at %3 cm.")
                             .arg(QString::fromStdString(w.name))
                             .arg(points.size())
                             .arg(double(level.voxelM) * 100, 0, 'f', 1));
}

}  // namespace plumb::studio
