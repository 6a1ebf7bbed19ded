#pragma once
// Plumb Studio's review of a recorded session: registered (by the engine, by hand from a room,
// or at a nudged pose) and compared with the model on a worker thread (app/core's runReview,
// as plumb review does), then shown: heatmap, histogram, timeline, element table, summary
// line, and the live fit while the pose is nudged. Reports are exported from it.

#include <QObject>
#include <optional>

#include <Eigen/Core>

#include "headset/registration/Scoring.h"
#include "report/Bcf.h"
#include "studio/StudioParts.h"

namespace plumb::studio {

class ReviewWork : public QObject {
  Q_OBJECT
 public:
  /// Connects the Review dock's requests.
  explicit ReviewWork(const StudioParts& parts);

  /// Reviews the session in `folder` (a background task). With `manualPose`: at that
  /// T_bim_from_world, recorded in the session's log. With `room`: aligned by hand from scratch
  /// in that pack workspace.
  void openSession(const QString& folder,
                   const std::optional<Eigen::Matrix4d>& manualPose = std::nullopt,
                   std::optional<int> room = std::nullopt);
  /// Manual alignment from scratch: the last session opened (even one that did not register),
  /// set level in room `room` of the pack, ready to nudge with live feedback.
  void alignInRoom(int room);
  /// The review's pose moved by the Review dock's nudge.
  Eigen::Matrix4d nudgedReviewPose() const;
  /// Fitness and RMSE of the reviewed scan at nudgedReviewPose(); nothing without a review.
  std::optional<Fitness> liveAlignment() const;
  /// By extension: .pdf, .csv, .bcf, .bcfzip, .ply (a background task).
  void exportReport(const QString& path);
  /// Lists the topics of a BCF archive of the site (2.1 or 3.0) in the Topics dock, with the
  /// element and room of each; a dialog names the file when it cannot be read.
  void openTopics(const QString& path, const QStringList& notes = {});
  /// Brings the coordinator's archive at `input` (or every archive of that folder) up to date
  /// with the review, into the new file `output` (a background task, as plumb review
  /// --bcf-in), then lists its topics. `version`: none for the input's.
  void updateTopics(const QString& input, const QString& output, std::optional<BcfVersion> version,
                    bool closeVerified);

 private:
  void showAlignmentFeedback();
  void showFrame(int frame);
  /// Shows the document's review: heatmap, histogram, timeline, table, summary line.
  void showReview();
  QString reviewSummary() const;

  StudioParts parts_;
};

}  // namespace plumb::studio
