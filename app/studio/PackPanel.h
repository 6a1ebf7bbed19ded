#pragma once
// The Pack dock of Plumb Studio's main window: the preparation parameters, the workspaces and
// their edits. It shows state and emits what the user asked for; the main window runs the work.

#include <QStringList>
#include <QVector>
#include <QWidget>
#include <map>

#include "headset/pack/Pack.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTimer;
class QVBoxLayout;

namespace plumb::studio {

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
  /// One field per parameter of the catalogue, in a scroll area.
  QWidget* createParameterFields();
  void layOutPreviewAndBuild(QVBoxLayout* layout);
  void layOutWorkspaces(QVBoxLayout* layout);
  void connectButtonsAndWorkspaces();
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

}  // namespace plumb::studio
