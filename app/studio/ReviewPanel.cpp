#include "studio/ReviewPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QResizeEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "core/ReviewJob.h"
#include "desktop/deviation/Tolerances.h"

namespace plumb::studio {
namespace {

constexpr int kElementRole = Qt::UserRole + 1;
constexpr int kSortRole = Qt::UserRole + 2;

}  // namespace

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
      rows_(new QSortFilterProxyModel(this)),
      split_(new QSplitter(this)) {
  summary_->setWordWrap(true);
  for (const std::string& preset : builtInTolerancePresets())
    tolerance_->addItem(presetLabel(preset), QString::fromStdString(preset));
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
  // The preset and the timeline share a row: the table below keeps the height.
  auto* presetAndFrame = new QHBoxLayout;
  presetAndFrame->addWidget(tolerance_, 2);
  presetAndFrame->addSpacing(12);
  presetAndFrame->addWidget(new QLabel(tr("Frame"), this));
  presetAndFrame->addWidget(timeline_, 3);
  presetAndFrame->addWidget(frame_);
  form->addRow(tr("Tolerances"), presetAndFrame);
  form->addRow(tr("Pose"), createNudgeRow());
  // A row of its own: the feedback's text is long, and must not widen the window.
  form->addRow(tr("Live fit"), feedback_);
  resetNudge();
  timeline_->setToolTip(tr("Scrub through the recording: the headset's frustum and what it saw"));
  setFrameCount(0);
  connect(timeline_, &QSlider::valueChanged, this, [this](int frame) {
    frame_->setText(tr("%1 of %2").arg(frame + 1).arg(timeline_->maximum() + 1));
    emit frameChosen(frame);
  });
  layout->addWidget(summary_);
  layout->addLayout(form);
  split_->addWidget(histogram_);
  split_->addWidget(table_);
  split_->setChildrenCollapsible(false);
  split_->setStretchFactor(0, 2);
  split_->setStretchFactor(1, 3);
  layout->addWidget(split_, 1);
  connect(table_, &QTableView::clicked, this, [this](const QModelIndex& index) {
    emit elementActivated(index.siblingAtColumn(0).data(kElementRole).toInt());
  });
}

void ReviewPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  constexpr double kWideAspect = 2.0;  // a dock below the 3D view is about 3 wide to 1 high
  const Qt::Orientation wanted = width() > kWideAspect * height() ? Qt::Horizontal : Qt::Vertical;
  if (split_->orientation() == wanted && splitSized_) return;
  split_->setOrientation(wanted);
  // The table gets the larger part: its columns need the width, or the height for rows.
  const int length = wanted == Qt::Horizontal ? split_->width() : split_->height();
  split_->setSizes({length * 2 / 5, length * 3 / 5});
  splitSized_ = true;
}

QHBoxLayout* ReviewPanel::createNudgeRow() {
  // Manual alignment: nudge the pose a step at a time, then review with it.
  step_->setRange(0.001, 0.5);
  step_->setDecimals(3);
  step_->setValue(0.01);
  step_->setSuffix(QStringLiteral(" m"));
  step_->setToolTip(
      tr("Nudge step: metres along x, y, z; tenths of a degree per centimetre for yaw"));
  auto* nudges = new QHBoxLayout;
  nudges->addWidget(step_);
  addNudgeButtons(nudges);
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
  nudges->addStretch(1);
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
  connect(applyNudge_, &QPushButton::clicked, this, &ReviewPanel::applyNudgeRequested);
  connect(reregister_, &QPushButton::clicked, this, &ReviewPanel::reregisterRequested);
  connect(alignInRoom_, &QPushButton::clicked, this, &ReviewPanel::alignInRoomRequested);
  return nudges;
}

void ReviewPanel::addNudgeButtons(QHBoxLayout* nudges) {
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

QString ReviewPanel::presetLabel(const std::string& preset) {
  if (preset == "din18202") return tr("DIN 18202 (structure)");
  if (preset == "din18202-finished") return tr("DIN 18202 (finished surfaces)");
  if (preset == "din18202-high") return tr("DIN 18202 (high requirements)");
  return QString::fromStdString(preset);  // a preset the engine gained: its name
}

QString ReviewPanel::tolerancePreset() const {
  return tolerance_->currentData().toString();
}

}  // namespace plumb::studio
