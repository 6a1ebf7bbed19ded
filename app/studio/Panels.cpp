#include "studio/Panels.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QTableView>
#include <QTimer>
#include <QTreeView>
#include <QVBoxLayout>
#include <cmath>

#include "core/ParameterCatalog.h"
#include "core/ReviewJob.h"

namespace plumb::studio {
namespace {

constexpr int kElementRole = Qt::UserRole + 1;
constexpr int kSortRole = Qt::UserRole + 2;

QString text(const std::string& s, const QString& fallback) {
  return s.empty() ? fallback : QString::fromStdString(s);
}

}  // namespace

ModelTreePanel::ModelTreePanel(QWidget* parent)
    : QWidget(parent),
      search_(new QLineEdit(this)),
      tree_(new QTreeView(this)),
      items_(new QStandardItemModel(this)),
      filter_(new QSortFilterProxyModel(this)) {
  search_->setPlaceholderText(tr("Search elements (name, type, GlobalId)"));
  search_->setClearButtonEnabled(true);
  filter_->setSourceModel(items_);
  filter_->setRecursiveFilteringEnabled(true);
  filter_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  filter_->setFilterKeyColumn(-1);
  tree_->setModel(filter_);
  tree_->setHeaderHidden(false);
  tree_->setUniformRowHeights(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(search_);
  layout->addWidget(tree_);
  connect(search_, &QLineEdit::textChanged, filter_, &QSortFilterProxyModel::setFilterFixedString);
  connect(items_, &QStandardItemModel::itemChanged, this, [this](QStandardItem*) {
    if (!updating_) emitVisibility();
  });
  connect(tree_->selectionModel(), &QItemSelectionModel::currentChanged, this,
          [this](const QModelIndex& current) {
            const QVariant e = current.siblingAtColumn(0).data(kElementRole);
            if (e.isValid()) emit elementSelected(e.toInt());
          });
}

void ModelTreePanel::showModel(const Model& model) {
  updating_ = true;
  elementCount_ = model.elements.size();
  items_->clear();
  itemOfElement_.clear();
  items_->setHorizontalHeaderLabels({tr("Element"), tr("GlobalId")});
  std::map<QString, QStandardItem*> storeys;
  std::map<std::pair<QString, QString>, QStandardItem*> types;
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    const ModelElement& element = model.elements[e];
    const QString storey = text(element.storey, tr("(no storey)"));
    const QString type = text(element.type, tr("(no type)"));
    const auto checkable = [](QStandardItem* item) {
      item->setCheckable(true);
      item->setCheckState(Qt::Checked);
      return item;
    };
    QStandardItem*& s = storeys[storey];
    if (!s) {
      s = checkable(new QStandardItem(storey));
      items_->appendRow({s, new QStandardItem});
    }
    QStandardItem*& t = types[{storey, type}];
    if (!t) {
      t = checkable(new QStandardItem(type));
      s->appendRow({t, new QStandardItem});
    }
    auto* item = checkable(new QStandardItem(text(element.name, tr("(unnamed)"))));
    item->setData(int(e), kElementRole);
    t->appendRow({item, new QStandardItem(QString::fromStdString(element.globalId))});
    itemOfElement_[int(e)] = item;
  }
  tree_->expandToDepth(0);
  tree_->resizeColumnToContents(0);
  updating_ = false;
}

void ModelTreePanel::setShown(const QString& storeyOrType, bool shown) {
  const QList<QStandardItem*> found =
      items_->findItems(storeyOrType, Qt::MatchExactly | Qt::MatchRecursive, 0);
  for (QStandardItem* item : found) item->setCheckState(shown ? Qt::Checked : Qt::Unchecked);
}

void ModelTreePanel::emitVisibility() {
  std::vector<bool> shown(elementCount_, true);
  for (const auto& [element, item] : itemOfElement_) {
    bool on = item->checkState() == Qt::Checked;
    for (const QStandardItem* p = item->parent(); p && on; p = p->parent())
      on = p->checkState() == Qt::Checked;
    shown[std::size_t(element)] = on;
  }
  emit visibilityChanged(shown);
}

void ModelTreePanel::selectElement(int element) {
  const auto it = itemOfElement_.find(element);
  if (it == itemOfElement_.end()) return;
  const QModelIndex index = filter_->mapFromSource(it->second->index());
  if (!index.isValid()) return;
  tree_->setCurrentIndex(index);
  tree_->scrollTo(index);
}

int ModelTreePanel::selectedElement() const {
  const QVariant e = tree_->currentIndex().siblingAtColumn(0).data(kElementRole);
  return e.isValid() ? e.toInt() : -1;
}

PackPanel::PackPanel(QWidget* parent)
    : QWidget(parent),
      build_(new QPushButton(tr("Build pack..."), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      bar_(new QProgressBar(this)),
      stage_(new QLabel(this)),
      summary_(new QLabel(this)),
      workspaces_(new QListWidget(this)),
      colouring_(new QComboBox(this)),
      writeEdits_(new QPushButton(tr("Write pack with edits"), this)),
      merge_(new QPushButton(tr("Merge"), this)),
      split_(new QPushButton(tr("Split"), this)),
      preview_(new QPushButton(tr("Preview workspaces"), this)),
      live_(new QCheckBox(tr("Live"), this)),
      liveTimer_(new QTimer(this)) {
  auto* form = new QFormLayout;
  const PackParameters defaults;
  for (const ParameterSpec& spec : packParameterSpecs()) {
    auto* field = new QDoubleSpinBox(this);
    const bool whole = spec.integer || spec.count;
    field->setDecimals(whole ? 0 : 3);
    field->setRange(spec.minimum, spec.maximum);
    field->setSingleStep(whole ? 1 : 0.025);
    field->setValue(parameterValue(defaults, spec));
    if (*spec.unit) field->setSuffix(QStringLiteral(" ") + QString::fromUtf8(spec.unit));
    field->setToolTip(QCoreApplication::translate("ParameterCatalog", spec.description));
    form->addRow(QString::fromLatin1(spec.option), field);
    fields_[QString::fromLatin1(spec.option)] = field;
    connect(field, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
      if (live_->isChecked() && preview_->isEnabled()) liveTimer_->start();
    });
  }
  build_->setToolTip(tr("Prepare the pack with these parameters (Ctrl+B)"));
  cancel_->setEnabled(false);
  bar_->setRange(0, 1000);
  bar_->setValue(0);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  stage_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  // The parameters scroll; the buttons, progress and summary stay in view.
  auto* parameters = new QWidget;
  parameters->setLayout(form);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(parameters);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(scroll, 1);
  auto* previewRow = new QHBoxLayout;
  previewRow->addWidget(preview_);
  previewRow->addWidget(live_);
  layout->addLayout(previewRow);
  preview_->setToolTip(
      tr("Show the grid cells kept, the probes, the sight lines between them "
         "and the workspaces they form, without casting the shells"));
  live_->setToolTip(
      tr("Preview again whenever a parameter changes (only the stages it "
         "affects are recomputed)"));
  live_->setChecked(true);
  preview_->setEnabled(false);
  liveTimer_->setSingleShot(true);
  liveTimer_->setInterval(600);
  connect(liveTimer_, &QTimer::timeout, this, &PackPanel::previewRequested);
  connect(preview_, &QPushButton::clicked, this, &PackPanel::previewRequested);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(build_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);
  layout->addWidget(bar_);
  layout->addWidget(stage_);
  layout->addWidget(summary_);
  colouring_->addItem(tr("Base level"));
  colouring_->addItem(tr("Fine level"));
  colouring_->addItem(tr("Coarse level"));
  colouring_->addItem(tr("Base level by element"));
  colouring_->setToolTip(tr("Which inner-shell points to preview, and how to colour them"));
  workspaces_->setToolTip(tr("Click a workspace to preview its inner shell"));
  workspaces_->setMaximumHeight(140);
  layout->addWidget(colouring_);
  layout->addWidget(workspaces_);
  writeEdits_->setToolTip(
      tr("Rewrite the pack with the edited workspaces: renamed, left out, merged or split"));
  writeEdits_->setEnabled(false);
  workspaces_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  merge_->setToolTip(
      tr("Merge the two selected workspaces into one (a room the grouping cut "
         "in two); only the merged workspace is rebuilt"));
  split_->setToolTip(
      tr("Split the selected workspace in two (two rooms the grouping joined), "
         "by its own sight lines; only its halves are rebuilt"));
  auto* regroup = new QHBoxLayout;
  regroup->addWidget(merge_);
  regroup->addWidget(split_);
  layout->addLayout(regroup);
  layout->addWidget(writeEdits_);
  updateRegroupButtons();
  connect(workspaces_, &QListWidget::itemSelectionChanged, this, &PackPanel::updateRegroupButtons);
  connect(merge_, &QPushButton::clicked, this, [this] {
    const QVector<int> rows = selectedWorkspaces();
    if (rows.size() == 2) emit mergeRequested(rows[0], rows[1]);
  });
  connect(split_, &QPushButton::clicked, this, [this] {
    const QVector<int> rows = selectedWorkspaces();
    if (rows.size() == 1) emit splitRequested(rows[0]);
  });
  connect(writeEdits_, &QPushButton::clicked, this, &PackPanel::writeEditsRequested);
  connect(workspaces_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    const int row = workspaces_->row(item);
    const bool included = item->checkState() == Qt::Checked;
    if (included != item->data(Qt::UserRole + 1).toBool())
      emit includeRequested(row, included);
    else if (item->text() != item->data(Qt::UserRole + 2).toString() && !item->text().isEmpty())
      emit renameRequested(row, item->text());
  });
  connect(workspaces_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0) emit shellRequested(row);
  });
  connect(colouring_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (workspaces_->currentRow() >= 0) emit shellRequested(workspaces_->currentRow());
  });
  connect(build_, &QPushButton::clicked, this, &PackPanel::buildRequested);
  connect(cancel_, &QPushButton::clicked, this, &PackPanel::cancelRequested);
}

PackParameters PackPanel::parameters() const {
  PackParameters p;
  for (const ParameterSpec& spec : packParameterSpecs())
    setParameterValue(p, spec, fields_.at(QString::fromLatin1(spec.option))->value());
  return p;
}

void PackPanel::setParameters(const PackParameters& parameters) {
  for (const ParameterSpec& spec : packParameterSpecs()) {
    QDoubleSpinBox* field = fields_.at(QString::fromLatin1(spec.option));
    const QSignalBlocker quiet(field);  // set by the program: no live preview
    field->setValue(parameterValue(parameters, spec));
  }
}

QDoubleSpinBox* PackPanel::field(const QString& option) const {
  const auto it = fields_.find(option);
  return it == fields_.end() ? nullptr : it->second;
}

void PackPanel::setRunning(bool running) {
  build_->setEnabled(!running);
  cancel_->setEnabled(running);
  for (auto& [name, field] : fields_) field->setEnabled(!running);
  merge_->setEnabled(!running && regroupingPossible_ && selectedWorkspaces().size() == 2);
  split_->setEnabled(!running && regroupingPossible_ && selectedWorkspaces().size() == 1);
  preview_->setEnabled(!running && modelOpen_);
  if (running) bar_->setValue(0);
}

void PackPanel::setProgress(const QString& stage, double fraction) {
  stage_->setText(stage);
  bar_->setValue(int(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000)));
}

void PackPanel::setSummary(const QString& text) {
  summary_->setText(text);
}

QString PackPanel::summary() const {
  return summary_->text();
}

void PackPanel::setWorkspaces(const QStringList& names, const QVector<bool>& included) {
  const QSignalBlocker quiet(workspaces_);
  const int current = workspaces_->currentRow();
  workspaces_->clear();
  for (int i = 0; i < names.size(); ++i) {
    auto* item = new QListWidgetItem(names[i], workspaces_);
    item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
    item->setCheckState(included.value(i, true) ? Qt::Checked : Qt::Unchecked);
    item->setData(Qt::UserRole + 1, included.value(i, true));  // what the edits say now
    item->setData(Qt::UserRole + 2, names[i]);
  }
  if (current >= 0 && current < names.size()) workspaces_->setCurrentRow(current);
}

bool PackPanel::livePreview() const {
  return live_->isChecked();
}

QVector<int> PackPanel::selectedWorkspaces() const {
  QVector<int> rows;
  for (const QModelIndex& index : workspaces_->selectionModel()->selectedRows())
    rows << index.row();
  std::sort(rows.begin(), rows.end());
  return rows;
}

void PackPanel::setRegroupingPossible(bool possible) {
  regroupingPossible_ = possible;
  updateRegroupButtons();
}

void PackPanel::setModelOpen(bool open) {
  modelOpen_ = open;
  preview_->setEnabled(open);
}

void PackPanel::updateRegroupButtons() {
  const int selected = workspaces_->selectionModel()->selectedRows().size();
  merge_->setEnabled(regroupingPossible_ && selected == 2);
  split_->setEnabled(regroupingPossible_ && selected == 1);
  if (!regroupingPossible_) {
    const QString why = tr("Open the model the pack was prepared from to merge or split");
    merge_->setStatusTip(why);
    split_->setStatusTip(why);
  }
}

int PackPanel::shellColouring() const {
  return colouring_->currentIndex();
}

DeviationHistogram::DeviationHistogram(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(90);
  setToolTip(
      tr("Signed deviation of the captured points on elements, -50 to +50 mm; points "
         "with no element (clutter) are not counted"));
}

void DeviationHistogram::setBins(const DeviationBins& bins) {
  bins_ = bins;
  update();
}

void DeviationHistogram::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const QRectF plot = QRectF(rect()).adjusted(8, 6, -8, -20);
  drawDeviationHistogram(painter, plot, bins_, palette().text().color());
  painter.drawText(plot, Qt::AlignTop | Qt::AlignRight,
                   tr("%1 points on elements, %2 beyond the scale, %3 with no element")
                       .arg(QLocale().toString(qulonglong(bins_.binned())))
                       .arg(QLocale().toString(qulonglong(bins_.beyond)))
                       .arg(QLocale().toString(qulonglong(bins_.withoutElement))));
}

ReviewPanel::ReviewPanel(QWidget* parent)
    : QWidget(parent),
      summary_(new QLabel(tr("Open a session to review it (File > Open Session)."), this)),
      timeline_(new QSlider(Qt::Horizontal, this)),
      frame_(new QLabel(this)),
      step_(new QDoubleSpinBox(this)),
      nudgeLabel_(new QLabel(this)),
      feedback_(new QLabel(this)),
      applyNudge_(new QPushButton(tr("Apply nudge"), this)),
      reregister_(new QPushButton(tr("Re-register"), this)),
      alignInRoom_(new QPushButton(tr("Align by hand..."), this)),
      sixDof_(new QCheckBox(tr("6 DoF"), this)),
      tolerance_(new QComboBox(this)),
      histogram_(new DeviationHistogram(this)),
      table_(new QTableView(this)),
      items_(new QStandardItemModel(this)),
      rows_(new QSortFilterProxyModel(this)) {
  summary_->setWordWrap(true);
  tolerance_->addItem(tr("DIN 18202 (structure)"), QStringLiteral("din18202"));
  tolerance_->addItem(tr("DIN 18202 (finished surfaces)"), QStringLiteral("din18202-finished"));
  tolerance_->addItem(tr("DIN 18202 (high requirements)"), QStringLiteral("din18202-high"));
  tolerance_->setToolTip(tr("Tolerance preset for the next review"));
  rows_->setSourceModel(items_);
  rows_->setSortRole(kSortRole);
  table_->setModel(rows_);
  table_->setSortingEnabled(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  form->addRow(tr("Tolerances"), tolerance_);
  auto* timeline = new QHBoxLayout;
  timeline->addWidget(timeline_, 1);
  timeline->addWidget(frame_);
  form->addRow(tr("Frame"), timeline);
  // Manual alignment: nudge the pose a step at a time, then review with it.
  step_->setRange(0.001, 0.5);
  step_->setDecimals(3);
  step_->setValue(0.01);
  step_->setSuffix(QStringLiteral(" m"));
  step_->setToolTip(
      tr("Nudge step: metres along x, y, z; tenths of a degree per centimetre for yaw"));
  auto* nudges = new QHBoxLayout;
  nudges->addWidget(step_);
  const char* labels[6] = {"x", "y", "z", "yaw", "pitch", "roll"};
  for (int axis = 0; axis < 6; ++axis) {
    for (int direction : {-1, 1}) {
      auto* button =
          new QPushButton(QString::fromLatin1(labels[axis]) +
                              (direction < 0 ? QStringLiteral("-") : QStringLiteral("+")),
                          this);
      button->setObjectName(QStringLiteral("nudge-%1%2")
                                .arg(QString::fromLatin1(labels[axis]), direction < 0 ? "-" : "+"));
      button->setMaximumWidth(48);
      connect(button, &QPushButton::clicked, this,
              [this, axis, direction] { nudge(axis, direction); });
      nudges->addWidget(button);
      if (axis >= 4) {
        button->setMaximumWidth(64);
        button->setVisible(false);
        tiltButtons_.push_back(button);
      }
    }
  }
  nudges->addWidget(sixDof_);
  sixDof_->setToolTip(
      tr("Also tilt the pose (pitch and roll); usually only the turn about the "
         "vertical is needed"));
  connect(sixDof_, &QCheckBox::toggled, this, [this](bool on) {
    for (QPushButton* b : tiltButtons_) b->setVisible(on);
    if (!on && !nudgeTilt_.isZero()) {
      nudgeTilt_.setZero();
      emit nudged();
    }
  });
  nudges->addWidget(nudgeLabel_);
  nudges->addWidget(feedback_, 1);
  feedback_->setToolTip(
      tr("How well the scan lies on the workspace at the nudged pose, "
         "measured as the registration measures it"));
  nudges->addWidget(applyNudge_);
  nudges->addWidget(reregister_);
  nudges->addWidget(alignInRoom_);
  alignInRoom_->setToolTip(
      tr("When the engine cannot register the session: set the scan level in the room selected "
         "in the Pack dock, then nudge it into place with the live fitness as a guide"));
  applyNudge_->setToolTip(
      tr("Review again with the nudged pose; it is recorded in the session's log"));
  reregister_->setToolTip(tr("Register the session again with the engine, from scratch"));
  form->addRow(tr("Pose"), nudges);
  resetNudge();
  connect(applyNudge_, &QPushButton::clicked, this, &ReviewPanel::applyNudgeRequested);
  connect(reregister_, &QPushButton::clicked, this, &ReviewPanel::reregisterRequested);
  connect(alignInRoom_, &QPushButton::clicked, this, &ReviewPanel::alignInRoomRequested);
  timeline_->setToolTip(tr("Scrub through the recording: the headset's frustum and what it saw"));
  setFrameCount(0);
  connect(timeline_, &QSlider::valueChanged, this, [this](int frame) {
    frame_->setText(tr("%1 of %2").arg(frame + 1).arg(timeline_->maximum() + 1));
    emit frameChosen(frame);
  });
  layout->addWidget(summary_);
  layout->addLayout(form);
  layout->addWidget(histogram_);
  layout->addWidget(table_, 1);
  connect(table_, &QTableView::clicked, this, [this](const QModelIndex& index) {
    emit elementActivated(index.siblingAtColumn(0).data(kElementRole).toInt());
  });
}

void ReviewPanel::showReview(const Model& model, const std::vector<ElementReview>& elements,
                             const QString& registrationSummary) {
  summary_->setText(registrationSummary);
  items_->clear();
  items_->setHorizontalHeaderLabels({tr("Element"), tr("Type"), tr("Storey"), tr("Status"),
                                     tr("Median |d| (mm)"), tr("p95 |d| (mm)"),
                                     tr("Displacement (mm)"), tr("Observed (%)")});
  for (std::size_t e = 0; e < elements.size() && e < model.elements.size(); ++e) {
    const ElementReview& r = elements[e];
    if (!inView(r)) continue;
    const ModelElement& m = model.elements[e];
    auto cell = [](const QString& shown, const QVariant& sortBy) {
      auto* item = new QStandardItem(shown);
      item->setData(sortBy, kSortRole);
      return item;
    };
    auto number = [&](double v) { return cell(QString::number(v, 'f', 1), v); };
    auto* name = cell(QString::fromStdString(m.name), QString::fromStdString(m.name));
    name->setData(int(e), kElementRole);
    const QString status = QString::fromLatin1(elementStatusName(r.status));
    items_->appendRow({name, cell(QString::fromStdString(m.type), QString::fromStdString(m.type)),
                       cell(QString::fromStdString(m.storey), QString::fromStdString(m.storey)),
                       cell(status, int(r.status)), number(r.figures.medianAbsM * 1000),
                       number(r.figures.p95AbsM * 1000), number(r.positionDeviationM * 1000),
                       number(r.observedShare * 100)});
  }
  table_->resizeColumnsToContents();
}

void ReviewPanel::resetNudge() {
  nudge_ = Vec3d::Zero();
  nudgeYaw_ = 0;
  nudgeTilt_.setZero();
  nudgeLabel_->setText(tr("as registered"));
  applyNudge_->setEnabled(false);
  emit nudged();
}

void ReviewPanel::setAlignmentFeedback(const QString& text) {
  feedback_->setText(text);
}

QString ReviewPanel::alignmentFeedback() const {
  return feedback_->text();
}

void ReviewPanel::nudge(int axis, int direction) {
  if (axis < 3)
    nudge_[axis] += direction * step_->value();
  else if (axis == 3)
    nudgeYaw_ += direction * step_->value() * 10;  // 1 cm of step: 0.1 degree
  else
    nudgeTilt_[axis - 4] += direction * step_->value() * 10;
  QString text = tr("%1, %2, %3 mm; yaw %4 deg")
                     .arg(nudge_.x() * 1000, 0, 'f', 0)
                     .arg(nudge_.y() * 1000, 0, 'f', 0)
                     .arg(nudge_.z() * 1000, 0, 'f', 0)
                     .arg(nudgeYaw_, 0, 'f', 2);
  if (!nudgeTilt_.isZero())
    text +=
        tr("; pitch %1, roll %2 deg").arg(nudgeTilt_.x(), 0, 'f', 2).arg(nudgeTilt_.y(), 0, 'f', 2);
  nudgeLabel_->setText(text);
  applyNudge_->setEnabled(true);
  emit nudged();
}

void ReviewPanel::setFrameCount(int frames) {
  const QSignalBlocker quiet(timeline_);
  timeline_->setRange(0, std::max(0, frames - 1));
  timeline_->setValue(0);
  timeline_->setEnabled(frames > 0);
  frame_->setText(frames > 0 ? tr("%1 of %2").arg(1).arg(frames) : QString());
}

QString ReviewPanel::tolerancePreset() const {
  return tolerance_->currentData().toString();
}

}  // namespace plumb::studio
