#pragma once
// What Plumb Studio has open, without widgets: the site's files (model, pack, project), the
// review shown (its outcome, live alignment feedback and timeline), the sessions reviewed, the
// room aligned by hand in, and what a project or the demo opens next.
// The main window shows it and runs the work; a unit test drives it without a display.

#include <QHash>
#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "core/AlignmentFeedback.h"
#include "core/ReviewJob.h"
#include "core/SessionTimeline.h"
#include "core/SiteProject.h"
#include "core/WorkspaceEdits.h"

namespace plumb {
class SitePreparer;
}

namespace plumb::studio {

class SiteDocument : public QObject {
  Q_OBJECT
 public:
  /// What to open once a model is in: a project's pack (for its edits and the rooms of its
  /// topics), then the demo's session or the project's topics.
  struct NextStep {
    enum class Kind { None, OpenPack, OpenSession, OpenTopics } kind = Kind::None;
    QString path;
  };

  /// What the review's summary line says, from the typed outcome.
  struct ReviewFigures {
    /// How the pose was found (by hand: a nudge applied, or a room chosen), from the outcome.
    AlignmentMethod method = AlignmentMethod::Geometry;
    QString room;
    double fitness = 0, inlierRmseM = 0, margin = 0;
    double translationSigmaM = 0;  ///< The registration's uncertainty.
  };

  explicit SiteDocument(QObject* parent = nullptr);

  QString modelPath() const { return modelPath_; }
  QString packPath() const { return packPath_; }
  QString projectPath() const { return projectPath_; }
  /// The folder of the current review; empty before one.
  QString sessionFolder() const { return sessionFolder_; }
  /// Each folder reviewed once, the latest last (as the project lists them).
  const QStringList& sessionsReviewed() const { return sessionsReviewed_; }
  /// The BCF archive the Topics dock lists; empty before one.
  QString topicsPath() const { return topicsPath_; }
  void setTopicsPath(const QString& path) { topicsPath_ = path; }

  /// The model at `path` is open, with the preparer indexed on it. False when the project
  /// opened was saved with another file (its SHA-256 differs); that expectation is then dropped.
  bool setModel(const QString& path, std::shared_ptr<const Model> model,
                std::shared_ptr<SitePreparer> preparer);
  /// The model open (null before one) and its preparer (for every preparation).
  std::shared_ptr<const Model> model() const { return model_; }
  std::shared_ptr<SitePreparer> preparer() const { return preparer_; }
  void setPackPath(const QString& path);
  /// A pack opened or built: its workspaces not edited yet.
  void setPack(std::shared_ptr<const Pack> pack);
  /// The pack as opened or built (null before one), and with the edits' merges and splits.
  std::shared_ptr<const Pack> pack() const { return pack_; }
  std::shared_ptr<const Pack> regrouped() const { return regrouped_; }
  /// The names, exclusions and regroupings of the pack's workspaces.
  const WorkspaceEdits& edits() const { return edits_; }
  /// Edits made or undone, with the pack their regroupings make.
  void setEdits(const WorkspaceEdits& edits, std::shared_ptr<const Pack> regrouped);
  /// Merges and splits need the model the pack was prepared from, and its preparer.
  bool canRegroup() const;
  /// Called once a model is in; takes the step it returns.
  NextStep takeStepAfterModel();
  /// Called once a pack is open; takes the step it returns.
  NextStep takeStepAfterPack();

  /// A review of `folder` starts. With `room`: aligned by hand from scratch in that room; with
  /// a manual pose: in the room aligned in so far; else the engine's registration. Returns the
  /// room aligned in by hand, if any.
  std::optional<int> startReview(const QString& folder, std::optional<int> room, bool manualPose);
  /// The last session a review was started for (even one that did not register).
  QString attemptedSession() const { return attemptedSession_; }
  /// The review of `folder` (started with startReview) is in: it is shown, its session is
  /// the current one and listed last.
  void setReview(const QString& folder, std::shared_ptr<const ReviewOutcome> review,
                 std::shared_ptr<const AlignmentFeedback> alignment);
  /// Whether the review shown is of another session or room than the one before it (a nudge
  /// applied reviews the same room again: the view can stay where the user put it).
  bool reviewMovedRoom() const { return reviewMovedRoom_; }
  /// Another model is open: no review is shown.
  void clearReview();
  /// The review shown (null when none), its live alignment feedback and its frames.
  std::shared_ptr<const ReviewOutcome> review() const { return review_; }
  std::shared_ptr<const AlignmentFeedback> alignment() const { return alignment_; }
  std::shared_ptr<const SessionTimeline> timeline() const { return timeline_; }
  /// The pose of the review (T_bim_from_world); identity when none.
  Eigen::Matrix4d reviewPose() const;
  /// reviewPose() nudged in the BIM frame, turned about the mean sensor position.
  Eigen::Matrix4d nudgedPose(const Vec3d& translationM, double yawDeg, double pitchDeg,
                             double rollDeg) const;
  ReviewFigures reviewFigures() const;

  /// A headset's Device Portal password, by device name; empty until given. Memory only: never
  /// written, not even to the project.
  QString devicePassword(const QString& device) const { return passwords_.value(device); }
  void setDevicePassword(const QString& device, const QString& password);

  /// The project as saved: these files and sessions (the window adds parameters, edits and
  /// devices).
  SiteProject project(const QString& modelSha256) const;
  /// The project is saved at `path` (or was opened from it).
  void setProjectPath(const QString& path);
  /// Takes a project's pack (when it exists), sessions, topics and model checksum; its edits
  /// and topics wait for its pack. The model (project.modelPath) is for the window to open.
  void projectOpened(const SiteProject& project, const QString& path);
  /// A project's edits, once its pack is open; nothing when none wait.
  std::optional<WorkspaceEdits> takePendingEdits();
  /// The demo: its pack once its model is in (for its workspaces), then its session.
  void demoOpened(const QString& packPath, const QString& sessionFolder);

 signals:
  /// The model's or the pack's path changed.
  void filesChanged();
  void projectPathChanged(const QString& path);
  /// A review is shown, or none is any more.
  void reviewChanged();

 private:
  QString modelPath_, packPath_, projectPath_, sessionFolder_;
  std::shared_ptr<const Model> model_;
  std::shared_ptr<SitePreparer> preparer_;
  std::shared_ptr<const Pack> pack_, regrouped_;
  WorkspaceEdits edits_;
  QStringList sessionsReviewed_;
  QString attemptedSession_;
  std::optional<int> manualRoom_;
  std::shared_ptr<const ReviewOutcome> review_;
  std::shared_ptr<const AlignmentFeedback> alignment_;
  std::shared_ptr<const SessionTimeline> timeline_;
  bool reviewMovedRoom_ = false;
  QString expectedModelSha_;  ///< From the project: the model it was saved with.
  std::optional<WorkspaceEdits> pendingEdits_;
  bool demoPackPending_ = false;
  QString pendingSession_;
  QString topicsPath_;
  bool topicsPending_ = false;  ///< A project's topics, to list once its pack is in.
  QHash<QString, QString> passwords_;
};

}  // namespace plumb::studio
