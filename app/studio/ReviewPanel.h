#pragma once
// The Review dock of Plumb Studio's main window: the registration summary, the tolerances,
// the timeline, the pose nudge, the histogram and the element table.

#include <QWidget>
#include <vector>

#include "desktop/deviation/ElementReview.h"
#include "desktop/model/Model.h"
#include "report/ReviewPresentation.h"
#include "studio/DeviationHistogram.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QHBoxLayout;
class QLabel;
class QPushButton;
class QSlider;
class QSortFilterProxyModel;
class QStandardItemModel;
class QSplitter;
class QTableView;

namespace plumb::studio {

/// The registration summary, the tolerance preset, the histogram and the element table.
class ReviewPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ReviewPanel(QWidget* parent = nullptr);
  void showReview(const Model& model, const std::vector<ElementReview>& elements,
                  const QString& registrationSummary);
  QString tolerancePreset() const;
  void setDeviations(const DeviationBins& bins) { histogram_->setBins(bins); }
  /// The recording's frames for the timeline (0: none).
  void setFrameCount(int frames);
  /// The nudge asked so far (BIM frame): metres and degrees of yaw.
  Vec3d nudgeTranslation() const { return nudge_; }
  double nudgeYawDeg() const { return nudgeYaw_; }
  /// With "6 DoF" on: pitch (about BIM X) and roll (about BIM Y), degrees; 0 otherwise.
  double nudgePitchDeg() const { return nudgeTilt_.x(); }
  double nudgeRollDeg() const { return nudgeTilt_.y(); }
  void resetNudge();
  /// The live fitness and RMSE at the nudged pose.
  void setAlignmentFeedback(const QString& text);
  QString alignmentFeedback() const;
  /// Adds one step along an axis (0 x, 1 y, 2 z, 3 yaw, 4 pitch, 5 roll) in a direction (+1
  /// or -1).
  void nudge(int axis, int direction);
  QPushButton* applyNudgeButton() const { return applyNudge_; }
  QSlider* timeline() const { return timeline_; }
  QTableView* table() const { return table_; }
  QSortFilterProxyModel* rows() const { return rows_; }
  DeviationHistogram* histogram() const { return histogram_; }

 signals:
  void elementActivated(int element);
  void frameChosen(int frame);
  /// Review again with the pose nudged by nudgeTranslation() and nudgeYawDeg().
  void applyNudgeRequested();
  /// Register again from scratch with the engine.
  void reregisterRequested();
  /// The nudge changed (or was reset).
  void nudged();
  /// Manual alignment from scratch in the room selected in the Pack dock.
  void alignInRoomRequested();

 protected:
  /// Side by side when the panel is wide and low (docked below the view), one above the other
  /// when it is tall (docked beside it): the table keeps rows to read either way.
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// The name shown for a built-in tolerance preset (builtInTolerancePresets()).
  static QString presetLabel(const std::string& preset);
  /// Manual alignment: the step, the buttons, the live fitness, Apply, Re-register, Align.
  QHBoxLayout* createNudgeRow();
  /// A - and a + button per axis (pitch and roll shown with "6 DoF" only).
  void addNudgeButtons(QHBoxLayout* nudges);
  QLabel* summary_;
  QSlider* timeline_;
  QLabel* frame_;
  QDoubleSpinBox* step_;
  QLabel* nudgeLabel_;
  QLabel* feedback_;
  QPushButton* applyNudge_;
  QPushButton* reregister_;
  QPushButton* alignInRoom_;
  Vec3d nudge_ = Vec3d::Zero();
  double nudgeYaw_ = 0;
  Eigen::Vector2d nudgeTilt_ = Eigen::Vector2d::Zero();
  QCheckBox* sixDof_;
  std::vector<QPushButton*> tiltButtons_;
  QComboBox* tolerance_;
  DeviationHistogram* histogram_;
  QTableView* table_;
  QStandardItemModel* items_;
  QSortFilterProxyModel* rows_;
  QSplitter* split_;         ///< The histogram and the table.
  bool splitSized_ = false;  ///< Its parts sized for its orientation.
};

}  // namespace plumb::studio
