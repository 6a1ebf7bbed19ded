#include "studio/document/SiteDocument.h"

#include <QFileInfo>

namespace plumb::studio {

SiteDocument::SiteDocument(QObject* parent) : QObject(parent) {}

bool SiteDocument::setModel(const QString& path, const QString& sha256) {
  const bool expected = expectedModelSha_.isEmpty() || expectedModelSha_ == sha256;
  expectedModelSha_.clear();
  modelPath_ = path;
  emit filesChanged();
  return expected;
}

void SiteDocument::setPackPath(const QString& path) {
  packPath_ = path;
  emit filesChanged();
}

SiteDocument::NextStep SiteDocument::takeStepAfterModel() {
  if (pendingEdits_ && !packPath_.isEmpty()) return {NextStep::Kind::OpenPack, packPath_};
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

void SiteDocument::reviewDone(const QString& folder) {
  sessionFolder_ = folder;
  sessionsReviewed_.removeAll(folder);
  sessionsReviewed_.append(folder);
}

SiteProject SiteDocument::project(const QString& modelSha256) const {
  SiteProject project;
  project.modelPath = modelPath_;
  project.modelSha256 = modelSha256;
  project.packPath = packPath_;
  project.sessions = sessionsReviewed_;
  return project;
}

void SiteDocument::setProjectPath(const QString& path) {
  projectPath_ = path;
  emit projectPathChanged(path);
}

void SiteDocument::projectOpened(const SiteProject& project, const QString& path) {
  packPath_ = QFileInfo::exists(project.packPath) ? project.packPath : QString();
  sessionsReviewed_ = project.sessions;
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
  setPackPath(packPath);
}

}  // namespace plumb::studio
