#pragma once
// The dock panels of Plumb Studio's main window: the model tree, the pack builder and the
// review. Each shows state and emits what the user asked for; the main window runs the work
// (the same app/core functions as the CLI).

#include <QVector>
#include <QWidget>
#include <map>
#include <memory>

#include "desktop/deviation/ElementReview.h"
#include "desktop/model/Model.h"
#include "headset/pack/Pack.h"
#include "report/ReviewPresentation.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QSlider;
class QProgressBar;
class QPushButton;
class QSortFilterProxyModel;
class QStandardItem;
class QStandardItemModel;
class QTableView;
class QTreeView;
class QComboBox;
class QCheckBox;
class QTimer;

namespace plumb::studio {

/// Storey, then type, then element, with a search field.
class ModelTreePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ModelTreePanel(QWidget* parent = nullptr);
  void showModel(const Model& model);
  void selectElement(int element);
  int selectedElement() const;
  QLineEdit* searchField() const { return search_; }
  QTreeView* tree() const { return tree_; }
  /// Shows or hides a storey, a type within it, or an element, as its check box does.
  void setShown(const QString& storeyOrType, bool shown);

 signals:
  void elementSelected(int element);
  /// Per element: whether it is shown (its box and its type's and storey's are checked).
  void visibilityChanged(const std::vector<bool>& shown);

 private:
  void emitVisibility();
  bool updating_ = false;
  std::size_t elementCount_ = 0;
  QLineEdit* search_;
  QTreeView* tree_;
  QStandardItemModel* items_;
  QSortFilterProxyModel* filter_;
  std::map<int, QStandardItem*> itemOfElement_;
};

/// Every preparation parameter (from the parameter catalogue), Build and Cancel, progress.
class PackPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PackPanel(QWidget* parent = nullptr);
  PackParameters parameters() const;
  void setParameters(const PackParameters& parameters);
  /// The field of a parameter by its CLI option name ("probe").
  QDoubleSpinBox* field(const QString& option) const;
  void setRunning(bool running);
  void setProgress(const QString& stage, double fraction);
  void setSummary(const QString& text);
  QString summary() const;
  /// The pack's workspaces, for the shell preview and the edits: a name can be edited in
  /// place, a check box leaves a workspace in or out.
  void setWorkspaces(const QStringList& names, const QVector<bool>& included);
  QPushButton* writeEditsButton() const { return writeEdits_; }
  QPushButton* mergeButton() const { return merge_; }
  QPushButton* splitButton() const { return split_; }
  QPushButton* previewButton() const { return preview_; }
  /// Whether a parameter change previews the workspaces by itself.
  bool livePreview() const;
  /// The selected workspaces, in list order.
  QVector<int> selectedWorkspaces() const;
  /// Merge and split need the model the pack was prepared from.
  void setRegroupingPossible(bool possible);
  /// The preview needs a model.
  void setModelOpen(bool open);
  QListWidget* workspaces() const { return workspaces_; }
  /// 0 base, 1 fine, 2 coarse level coloured by level; 3 base level coloured by element.
  int shellColouring() const;
  QPushButton* buildButton() const { return build_; }
  QPushButton* cancelButton() const { return cancel_; }

 signals:
  void buildRequested();
  void cancelRequested();
  /// Show workspace `index`'s inner shell (see shellColouring).
  void shellRequested(int index);
  void renameRequested(int index, const QString& name);
  void includeRequested(int index, bool included);
  void writeEditsRequested();
  /// Merge the second workspace into the first / split one in two.
  void mergeRequested(int first, int second);
  void splitRequested(int index);
  /// Show the cells, probes, sight lines and workspaces these parameters make.
  void previewRequested();

 private:
  std::map<QString, QDoubleSpinBox*> fields_;
  QPushButton* build_;
  QPushButton* cancel_;
  QProgressBar* bar_;
  QLabel* stage_;
  QLabel* summary_;
  QListWidget* workspaces_;
  QComboBox* colouring_;
  QPushButton* writeEdits_;
  void updateRegroupButtons();
  bool regroupingPossible_ = false;
  bool modelOpen_ = false;
  QPushButton* merge_;
  QPushButton* split_;
  QPushButton* preview_;
  QCheckBox* live_;
  QTimer* liveTimer_;
};

/// The distribution of signed deviations, -50..50 mm in 2 mm bins, in the reports' colours.
class DeviationHistogram : public QWidget {
  Q_OBJECT
 public:
  explicit DeviationHistogram(QWidget* parent = nullptr);
  /// The bins to draw (see binDeviations): the same as the PDF's.
  void setBins(const DeviationBins& bins);
  const DeviationBins& bins() const { return bins_; }
  QSize sizeHint() const override { return {420, 110}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  DeviationBins bins_;
};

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

 private:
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
};

}  // namespace plumb::studio
