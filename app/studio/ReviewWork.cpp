#include "studio/ReviewWork.h"

#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QSortFilterProxyModel>

#include "core/AlignmentFeedback.h"
#include "core/ErrorText.h"
#include "core/ReviewJob.h"
#include "core/SessionTimeline.h"
#include "desktop/deviation/Tolerances.h"
#include "report/CoordinatorBcf.h"
#include "report/ReviewExport.h"
#include "report/ReviewPresentation.h"
#include "report/SiteTopics.h"
#include "studio/Dialogs.h"
#include "studio/ModelTreePanel.h"
#include "studio/PackPanel.h"
#include "studio/ReviewPanel.h"
#include "studio/SceneView.h"
#include "studio/TaskRunner.h"
#include "studio/TopicsPanel.h"
#include "studio/document/SiteDocument.h"

namespace plumb::studio {
namespace {

// The box (xmin, xmax, ymin, ymax, zmin, zmax) holding 96% of the points along each axis: the
// room captured, without the few points seen through a door or a window.
std::optional<std::array<double, 6>> bulkBounds(const std::vector<Vec3f>& points) {
  if (points.empty()) return std::nullopt;
  std::array<double, 6> box{};
  std::vector<float> along(points.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < points.size(); ++i) along[i] = points[i][k];
    const auto at = [&](double share) {
      const auto nth = along.begin() + std::ptrdiff_t(share * double(along.size() - 1));
      std::nth_element(along.begin(), nth, along.end());
      return double(*nth);
    };
    box[2 * std::size_t(k)] = at(0.02);
    box[2 * std::size_t(k) + 1] = at(0.98);
  }
  return box;
}

}  // namespace

ReviewWork::ReviewWork(const StudioParts& parts) : QObject(parts.window), parts_(parts) {
  connect(parts_.review, &ReviewPanel::frameChosen, this, &ReviewWork::showFrame);
  connect(parts_.review, &ReviewPanel::reregisterRequested, this, [this] {
    if (!parts_.document->sessionFolder().isEmpty()) openSession(parts_.document->sessionFolder());
  });
  connect(parts_.review, &ReviewPanel::applyNudgeRequested, this, [this] {
    if (parts_.document->review())
      openSession(parts_.document->sessionFolder(), nudgedReviewPose());
  });
  connect(parts_.review, &ReviewPanel::nudged, this, &ReviewWork::showAlignmentFeedback);
  connect(parts_.review, &ReviewPanel::alignInRoomRequested, this, [this] {
    const int room = parts_.pack->workspaces()->currentRow();
    if (room < 0) {
      parts_.dialogs->error(
          parts_.window, tr("Align by hand"),
          tr("Select the room the session was recorded in, in the Pack dock's list "
             "of workspaces, then try again."));
      return;
    }
    alignInRoom(room);
  });
}

Eigen::Matrix4d ReviewWork::nudgedReviewPose() const {
  return parts_.document->nudgedPose(parts_.review->nudgeTranslation(),
                                     parts_.review->nudgeYawDeg(), parts_.review->nudgePitchDeg(),
                                     parts_.review->nudgeRollDeg());
}

std::optional<Fitness> ReviewWork::liveAlignment() const {
  if (!parts_.document->alignment()) return std::nullopt;
  return parts_.document->alignment()->at(nudgedReviewPose());
}

void ReviewWork::showAlignmentFeedback() {
  const std::shared_ptr<const AlignmentFeedback> alignment = parts_.document->alignment();
  if (!alignment) {
    parts_.review->setAlignmentFeedback(QString());
    return;
  }
  const Fitness now = alignment->at(nudgedReviewPose());
  const Fitness reviewed = alignment->at(parts_.document->reviewPose());
  parts_.review->setAlignmentFeedback(tr("fitness %1, RMSE %2 mm (reviewed pose: %3, %4 mm)")
                                          .arg(now.share, 0, 'f', 3)
                                          .arg(now.rmse * 1000, 0, 'f', 1)
                                          .arg(reviewed.share, 0, 'f', 3)
                                          .arg(reviewed.rmse * 1000, 0, 'f', 1));
}

void ReviewWork::openSession(const QString& folder,
                             const std::optional<Eigen::Matrix4d>& manualPose,
                             std::optional<int> room) {
  if (!parts_.document->model() || parts_.document->packPath().isEmpty()) {
    parts_.dialogs->error(
        parts_.window, tr("Open a session"),
        tr("A review needs the model and its pack: open or build the pack first."));
    return;
  }
  auto outcome = std::make_shared<ReviewOutcome>();
  auto feedback = std::make_shared<std::shared_ptr<const AlignmentFeedback>>();
  ReviewRequest request;
  request.modelPath = parts_.document->modelPath();
  request.registration.packPath = parts_.document->packPath();
  request.registration.sessionFolder = folder;
  request.manualPose = manualPose;
  request.recordManualPose = manualPose.has_value();
  request.manualRoom = parts_.document->startReview(folder, room, manualPose.has_value());
  try {
    request.review.tolerances = tolerancePreset(parts_.review->tolerancePreset().toStdString());
  } catch (const Error& e) {
    parts_.dialogs->error(parts_.window, tr("Tolerances"), QString::fromStdString(e.detail()));
    return;
  }
  request.registration.keepRecording = true;            // for the timeline
  request.registration.keepRegisteredWorkspace = true;  // for the live alignment feedback
  parts_.tasks->run(
      tr("Reviewing %1").arg(QFileInfo(folder).fileName()),
      [outcome, feedback, request](const Progress& progress) {
        *outcome = runReview(request, progress);
        *feedback = std::make_shared<const AlignmentFeedback>(outcome->registration);
      },
      [this, outcome, feedback, folder] {
        parts_.document->setReview(folder, outcome, *feedback);
        showReview();
      });
}

void ReviewWork::showReview() {
  const std::shared_ptr<const ReviewOutcome> outcome = parts_.document->review();
  parts_.review->resetNudge();
  // As the reports show them: points with no element are grey and not counted.
  const std::vector<float> shown = shownDeviations(outcome->deviations);
  parts_.scene->showDeviations(outcome->points, shown, kDefaultDeviationRangeM);
  const std::optional<std::array<double, 6>> room = bulkBounds(outcome->points);
  if (room && parts_.document->reviewMovedRoom())
    parts_.scene->frameBox(*room);  // not the whole site
  parts_.review->setDeviations(binDeviations(shown));
  parts_.scene->showPath(parts_.document->timeline()->path());
  parts_.review->setFrameCount(int(parts_.document->timeline()->frames()));
  showFrame(0);
  parts_.review->showReview(outcome->model, outcome->elements, reviewSummary());
  parts_.status->setText(tr("Session %1 reviewed: %2 elements in view.")
                             .arg(QFileInfo(parts_.document->sessionFolder()).fileName())
                             .arg(parts_.review->rows()->rowCount()));
}

QString ReviewWork::reviewSummary() const {
  const SiteDocument::ReviewFigures f = parts_.document->reviewFigures();
  QString text;
  switch (f.method) {
    case AlignmentMethod::ByHand:
      text =
          tr("Aligned by hand in %1 (engine: fitness %2, RMSE %3 mm, margin %4); "
             "uncertainty %5 mm.");
      break;
    case AlignmentMethod::Markers:
      text =
          tr("Placed by QR markers in %1: fitness %2, RMSE %3 mm, margin %4; "
             "uncertainty %5 mm.");
      break;
    case AlignmentMethod::Hybrid:
      text =
          tr("Registered in %1 from QR markers refined on the geometry: fitness %2, RMSE %3 "
             "mm, margin %4; uncertainty %5 mm.");
      break;
    case AlignmentMethod::Geometry:
      text =
          tr("Registered in %1: fitness %2, RMSE %3 mm, margin to the runner-up %4; "
             "uncertainty %5 mm.");
      break;
  }
  return text.arg(f.room)
      .arg(f.fitness, 0, 'f', 3)
      .arg(f.inlierRmseM * 1000, 0, 'f', 1)
      .arg(f.margin, 0, 'f', 3)
      .arg(f.translationSigmaM * 1000, 0, 'f', 1);
}

void ReviewWork::alignInRoom(int room) {
  const QString session = parts_.document->attemptedSession();
  if (session.isEmpty()) {
    parts_.dialogs->error(parts_.window, tr("Align by hand"),
                          tr("Open the session first (File > Open Session)."));
    return;
  }
  openSession(session, std::nullopt, room);
}

void ReviewWork::exportReport(const QString& path) {
  const std::shared_ptr<const ReviewOutcome> review = parts_.document->review();
  if (!review) return;
  ReviewReportOptions options;
  options.modelPath = parts_.document->modelPath().toStdString();
  options.sessionFolder = parts_.document->sessionFolder().toStdString();
  // The file's ending chooses the format; any other ending gets the PDF.
  const ReviewExport out{reviewFormatOf(path).value_or(ReviewFormat::Pdf), path.toStdString()};
  parts_.tasks->run(
      tr("Exporting %1").arg(QFileInfo(path).fileName()),
      [review, options, out](const Progress& progress) {
        exportReview(*review, {out}, options, progress);
      },
      [this, path] { parts_.status->setText(tr("Exported %1.").arg(path)); });
}

void ReviewWork::updateTopics(const QString& input, const QString& output,
                              std::optional<BcfVersion> version, bool closeVerified) {
  const std::shared_ptr<const ReviewOutcome> review = parts_.document->review();
  if (!review) {
    parts_.dialogs->error(parts_.window, tr("Update the topics"),
                          tr("Review a session first: its findings update the topics."));
    return;
  }
  ReviewReportOptions options;
  options.modelPath = parts_.document->modelPath().toStdString();
  options.sessionFolder = parts_.document->sessionFolder().toStdString();
  CoordinatorBcfRequest request;
  request.input = input.toStdString();
  request.outputs = {{output.toStdString(), version}};
  request.update.date = isoUtcNow();
  request.update.sessionName = QFileInfo(parts_.document->sessionFolder()).fileName().toStdString();
  request.update.closeVerified = closeVerified;
  auto result = std::make_shared<CoordinatorBcfResult>();
  parts_.tasks->run(
      tr("Updating the topics of %1").arg(QFileInfo(input).fileName()),
      [review, options, request, result](const Progress&) {
        *result = updateCoordinatorBcf(request, *review, withDefaults(options));
      },
      [this, result, output] {
        const BcfUpdateSummary& s = result->summary;
        QStringList notes;
        for (const std::string& n : result->notes) notes << QString::fromStdString(n);
        openTopics(output, notes);
        parts_.status->setText(
            tr("Topics updated in %1: %2 verified, %3 still out, %4 new, %5 closed.")
                .arg(QFileInfo(output).fileName())
                .arg(s.verified)
                .arg(s.stillOut)
                .arg(s.added)
                .arg(s.closed));
      });
}

void ReviewWork::showFrame(int frame) {
  const std::shared_ptr<const SessionTimeline> timeline = parts_.document->timeline();
  if (!timeline || frame < 0 || std::size_t(frame) >= timeline->frames()) return;
  const TimelineFrame f = timeline->frame(std::size_t(frame));
  parts_.scene->showFrame(f.eye, f.farCorners, f.points);
}

void ReviewWork::openTopics(const QString& path, const QStringList& notes) {
  if (!parts_.document->model()) {
    parts_.dialogs->error(parts_.window, tr("Open topics"),
                          tr("Open the site's model first: topics are shown on its elements."));
    return;
  }
  try {
    const BcfArchive archive = readBcf(path.toStdString());
    const std::shared_ptr<const Pack> pack = parts_.document->regrouped();
    const std::vector<SiteTopic> topics =
        siteTopics(archive, *parts_.document->model(), pack.get());
    parts_.topics->showTopics(topics, QFileInfo(path).fileName(), notes);
    parts_.topics->parentWidget()->raise();
    parts_.document->setTopicsPath(path);
    parts_.status->setText(
        tr("Topics of %1: %2.").arg(QFileInfo(path).fileName()).arg(topics.size()));
  } catch (const Error& e) {
    parts_.dialogs->error(parts_.window, tr("Open topics"), userMessage(e));
  }
}

}  // namespace plumb::studio
