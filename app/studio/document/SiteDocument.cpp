#include "studio/document/SiteDocument.h"

#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <utility>

namespace plumb::studio {

SiteDocument::SiteDocument(QObject* parent) : QObject(parent) {}

bool SiteDocument::setModel(const QString& path, std::shared_ptr<const Model> model,
                            std::shared_ptr<SitePreparer> preparer) {
  const QString sha256 = QString::fromStdString(model->sha256);
  const bool expected = expectedModelSha_.isEmpty() || expectedModelSha_ == sha256;
  expectedModelSha_.clear();
  modelPath_ = path;
  model_ = std::move(model);
  preparer_ = std::move(preparer);
  emit filesChanged();
  return expected;
}

void SiteDocument::setPack(std::shared_ptr<const Pack> pack) {
  pack_ = std::move(pack);
  regrouped_ = pack_;
  edits_ = {};
}

void SiteDocument::setEdits(const WorkspaceEdits& edits, std::shared_ptr<const Pack> regrouped) {
  edits_ = edits;
  regrouped_ = std::move(regrouped);
}

bool SiteDocument::canRegroup() const {
  return pack_ && model_ && preparer_ &&
         (pack_->sourceSha256.empty() || pack_->sourceSha256 == model_->sha256);
}

void SiteDocument::setPackPath(const QString& path) {
  packPath_ = path;
  emit filesChanged();
}

SiteDocument::NextStep SiteDocument::takeStepAfterModel() {
  const bool demoPack = std::exchange(demoPackPending_, false);
  if ((pendingEdits_ || demoPack || topicsPending_) && !packPath_.isEmpty())
    return {NextStep::Kind::OpenPack, packPath_};
  return takeStepAfterPack();
}

SiteDocument::NextStep SiteDocument::takeStepAfterPack() {
  if (std::exchange(topicsPending_, false)) return {NextStep::Kind::OpenTopics, topicsPath_};
  if (pendingSession_.isEmpty()) return {};
  NextStep step{NextStep::Kind::OpenSession, pendingSession_};
  pendingSession_.clear();
  return step;
}

std::optional<int> SiteDocument::startReview(const QString& folder, std::optional<int> room,
                                             bool manualPose) {
  if (room)
    manualRoom_ = room;  // aligning by hand from scratch in this room
  else if (!manualPose)
    manualRoom_.reset();  // the engine's registration again
  attemptedSession_ = folder;
  return manualRoom_;
}

void SiteDocument::setReview(const QString& folder, std::shared_ptr<const ReviewOutcome> review,
                             std::shared_ptr<const AlignmentFeedback> alignment) {
  const auto room = [](const ReviewOutcome& r) {
    return r.registration.registration.result.workspace;
  };
  reviewMovedRoom_ = !review_ || folder != sessionFolder_ || room(*review_) != room(*review);
  sessionFolder_ = folder;
  sessionsReviewed_.removeAll(folder);
  sessionsReviewed_.append(folder);
  review_ = std::move(review);
  alignment_ = std::move(alignment);
  timeline_ = std::make_shared<const SessionTimeline>(review_->registration.recording, reviewPose(),
                                                      review_->model.origin);
  emit reviewChanged();
}

void SiteDocument::clearReview() {
  review_.reset();
  alignment_.reset();
  timeline_.reset();
  emit reviewChanged();
}

Eigen::Matrix4d SiteDocument::reviewPose() const {
  return review_ ? review_->registration.registration.result.T_bim_from_world
                 : Eigen::Matrix4d::Identity();
}

Eigen::Matrix4d SiteDocument::nudgedPose(const Vec3d& translationM, double yawDeg, double pitchDeg,
                                         double rollDeg) const {
  if (!review_) return reviewPose();
  const Vec3d pivot = review_->sensorCentre.cast<double>() + review_->model.origin;
  return plumb::nudgedPose(reviewPose(), translationM, yawDeg, pivot, pitchDeg, rollDeg);
}

SiteDocument::ReviewFigures SiteDocument::reviewFigures() const {
  if (!review_) return {};
  const RegistrationResult& r = review_->registration.registration.result;
  const Eigen::Matrix3d translation =
      review_->registrationUncertainty.covariance.bottomRightCorner<3, 3>();
  return {review_->registration.method,
          QString::fromStdString(r.workspaceName),
          r.fitness,
          r.inlierRmse,
          r.margin,
          std::sqrt(std::max(0.0, translation.trace()))};
}

void SiteDocument::setDevicePassword(const QString& device, const QString& password) {
  passwords_.insert(device, password);
}

SiteProject SiteDocument::project(const QString& modelSha256) const {
  SiteProject project;
  project.modelPath = modelPath_;
  project.modelSha256 = modelSha256;
  project.packPath = packPath_;
  project.sessions = sessionsReviewed_;
  project.topicsPath = topicsPath_;
  return project;
}

void SiteDocument::setProjectPath(const QString& path) {
  projectPath_ = path;
  emit projectPathChanged(path);
}

void SiteDocument::projectOpened(const SiteProject& project, const QString& path) {
  packPath_ = QFileInfo::exists(project.packPath) ? project.packPath : QString();
  sessionsReviewed_ = project.sessions;
  topicsPath_ = QFileInfo::exists(project.topicsPath) ? project.topicsPath : QString();
  topicsPending_ = !topicsPath_.isEmpty();
  expectedModelSha_ = project.modelSha256;
  pendingEdits_.reset();
  if (!project.edits.empty()) pendingEdits_ = project.edits;
  emit filesChanged();
  setProjectPath(path);
}

std::optional<WorkspaceEdits> SiteDocument::takePendingEdits() {
  std::optional<WorkspaceEdits> edits;
  edits.swap(pendingEdits_);
  return edits;
}

void SiteDocument::demoOpened(const QString& packPath, const QString& sessionFolder) {
  pendingSession_ = sessionFolder;
  demoPackPending_ = true;
  setPackPath(packPath);
}

}  // namespace plumb::studio
