#include "studio/PackPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/ParameterCatalog.h"

namespace plumb::studio {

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
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(createParameterFields(), 1);
  layOutPreviewAndBuild(layout);
  layOutWorkspaces(layout);
  connectButtonsAndWorkspaces();
}

QWidget* PackPanel::createParameterFields() {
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
  // The parameters scroll; the buttons, progress and summary stay in view.
  auto* parameters = new QWidget;
  parameters->setLayout(form);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(parameters);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  return scroll;
}

void PackPanel::layOutPreviewAndBuild(QVBoxLayout* layout) {
  build_->setToolTip(tr("Prepare the pack with these parameters (Ctrl+B)"));
  cancel_->setEnabled(false);
  bar_->setRange(0, 1000);
  bar_->setValue(0);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  stage_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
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
}

void PackPanel::layOutWorkspaces(QVBoxLayout* layout) {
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
}

void PackPanel::connectButtonsAndWorkspaces() {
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

}  // namespace plumb::studio
