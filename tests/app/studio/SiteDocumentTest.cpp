// Plumb Studio's site document without a display: what a project and the demo open next, the
// model a project expects, the room aligned in by hand, the sessions reviewed and the review's
// figures and pose.

#include "studio/document/SiteDocument.h"

#include <gtest/gtest.h>

#include <QFile>

#include "TestSupport.h"

namespace {

using plumb::studio::SiteDocument;
using Kind = SiteDocument::NextStep::Kind;

std::shared_ptr<const plumb::Model> modelWithSha(const std::string& sha256) {
  auto model = std::make_shared<plumb::Model>();
  model->sha256 = sha256;
  return model;
}

// A review registered in `room`, made by hand: fitness 0.9, RMSE 12 mm, margin 0.3, 1.5 m along
// x, a translation uncertainty of 5 mm.
std::shared_ptr<const plumb::ReviewOutcome> reviewIn(
    const std::string& room, plumb::AlignmentMethod method = plumb::AlignmentMethod::Geometry) {
  auto outcome = std::make_shared<plumb::ReviewOutcome>();
  outcome->registration.method = method;
  plumb::RegistrationResult& r = outcome->registration.registration.result;
  r.workspaceName = room;
  r.fitness = 0.9;
  r.inlierRmse = 0.012;
  r.margin = 0.3;
  r.T_bim_from_world = Eigen::Matrix4d::Identity();
  r.T_bim_from_world(0, 3) = 1.5;
  outcome->registrationUncertainty.covariance(3, 3) = 9e-6;
  outcome->registrationUncertainty.covariance(4, 4) = 16e-6;
  return outcome;
}

TEST(SiteDocument, AProjectOpensItsPackOnceTheModelIsInAndItsEditsOnceThePackIs) {
  const plumb::test::TempDir dir;
  const QString base = QString::fromStdString(dir.path().string());
  const QString pack = base + "/site.plumbpack";
  {
    QFile file(pack);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  }
  plumb::SiteProject project;
  project.modelPath = base + "/model.glb";
  project.modelSha256 = "abc";
  project.packPath = pack;
  project.sessions = QStringList{base + "/s1"};
  project.edits.names = {{0, "Kitchen"}};
  SiteDocument document;
  QStringList titles;
  int filesChanged = 0;
  QObject::connect(&document, &SiteDocument::projectPathChanged,
                   [&](const QString& path) { titles << path; });
  QObject::connect(&document, &SiteDocument::filesChanged, [&] { ++filesChanged; });
  document.projectOpened(project, base + "/site.plumbsite");
  EXPECT_EQ(titles, QStringList{base + "/site.plumbsite"});
  EXPECT_EQ(document.packPath(), pack);
  EXPECT_EQ(document.sessionsReviewed(), project.sessions);
  EXPECT_TRUE(document.setModel(project.modelPath, modelWithSha("abc"), nullptr));
  const SiteDocument::NextStep next = document.takeStepAfterModel();
  EXPECT_EQ(next.kind, Kind::OpenPack);
  EXPECT_EQ(next.path, pack);
  const std::optional<plumb::WorkspaceEdits> edits = document.takePendingEdits();
  ASSERT_TRUE(edits.has_value());
  EXPECT_EQ(edits->names.at(0), "Kitchen");
  EXPECT_FALSE(document.takePendingEdits().has_value());
  EXPECT_EQ(document.takeStepAfterModel().kind, Kind::None);
  EXPECT_GE(filesChanged, 2);
  // Saved again: the project lists these files and sessions.
  const plumb::SiteProject saved = document.project("abc");
  EXPECT_EQ(saved.modelPath, project.modelPath);
  EXPECT_EQ(saved.packPath, pack);
  EXPECT_EQ(saved.sessions, project.sessions);
}

TEST(SiteDocument, AProjectListsItsTopicsOnceItsPackIsInForTheirRooms) {
  const plumb::test::TempDir dir;
  const QString base = QString::fromStdString(dir.path().string());
  const QString pack = base + "/site.plumbpack", topics = base + "/site-topics.bcf";
  for (const QString& path : {pack, topics}) {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  }
  plumb::SiteProject project;
  project.packPath = pack;
  project.topicsPath = topics;  // no edits: the pack opens for the topics' rooms
  SiteDocument document;
  document.projectOpened(project, base + "/site.plumbsite");
  EXPECT_EQ(document.takeStepAfterModel().kind, Kind::OpenPack);
  const SiteDocument::NextStep next = document.takeStepAfterPack();
  EXPECT_EQ(next.kind, Kind::OpenTopics);
  EXPECT_EQ(next.path, topics);
  EXPECT_EQ(document.takeStepAfterPack().kind, Kind::None);
  EXPECT_EQ(document.project("").topicsPath, topics);
  // Topics whose file is gone are not opened, nor kept in the project.
  project.topicsPath = base + "/gone.bcf";
  document.projectOpened(project, base + "/site.plumbsite");
  EXPECT_EQ(document.takeStepAfterPack().kind, Kind::None);
  EXPECT_TRUE(document.project("").topicsPath.isEmpty());
}

TEST(SiteDocument, AProjectWhosePackIsGoneOpensNoPackAndAChangedModelIsSaidOnce) {
  plumb::SiteProject project;
  project.packPath = "/no/such/site.plumbpack";
  project.modelSha256 = "abc";
  SiteDocument document;
  document.projectOpened(project, "/tmp/site.plumbsite");
  EXPECT_TRUE(document.packPath().isEmpty());
  EXPECT_FALSE(document.setModel("/tmp/model.glb", modelWithSha("other"), nullptr));
  EXPECT_TRUE(document.setModel("/tmp/model.glb", modelWithSha("other"), nullptr));  // asked once
}

TEST(SiteDocument, TheDemoOpensItsPackOnceTheModelIsInThenReviewsItsSession) {
  SiteDocument document;
  document.demoOpened("/demo/site.plumbpack", "/demo/session");
  EXPECT_EQ(document.packPath(), "/demo/site.plumbpack");
  const SiteDocument::NextStep pack = document.takeStepAfterModel();
  EXPECT_EQ(pack.kind, Kind::OpenPack);
  EXPECT_EQ(pack.path, "/demo/site.plumbpack");
  const SiteDocument::NextStep session = document.takeStepAfterPack();
  EXPECT_EQ(session.kind, Kind::OpenSession);
  EXPECT_EQ(session.path, "/demo/session");
  EXPECT_EQ(document.takeStepAfterPack().kind, Kind::None);
  EXPECT_EQ(document.takeStepAfterModel().kind, Kind::None);
}

TEST(SiteDocument, KeepsTheRoomAlignedInByHandUntilTheEngineRegistersAgain) {
  SiteDocument document;
  EXPECT_EQ(document.startReview("/s", 2, false), std::optional<int>(2));
  EXPECT_EQ(document.attemptedSession(), "/s");
  EXPECT_TRUE(document.sessionFolder().isEmpty());  // not reviewed yet
  EXPECT_EQ(document.startReview("/s", std::nullopt, true), std::optional<int>(2));  // a nudge
  EXPECT_EQ(document.startReview("/s", std::nullopt, false), std::nullopt);
}

TEST(SiteDocument, APackOpenedDropsTheEditsOfThePackBefore) {
  SiteDocument document;
  auto pack = std::make_shared<const plumb::Pack>();
  document.setPack(pack);
  EXPECT_EQ(document.regrouped(), pack);
  plumb::WorkspaceEdits edits;
  edits.excluded = {1};
  auto regrouped = std::make_shared<const plumb::Pack>();
  document.setEdits(edits, regrouped);
  EXPECT_EQ(document.regrouped(), regrouped);
  EXPECT_FALSE(document.edits().empty());
  EXPECT_FALSE(document.canRegroup());  // no model, no preparer
  document.setPack(pack);
  EXPECT_TRUE(document.edits().empty());
  EXPECT_EQ(document.regrouped(), pack);
}

TEST(SiteDocument, KeepsDevicePasswordsInMemoryAndOutOfTheProject) {
  SiteDocument document;
  EXPECT_TRUE(document.devicePassword("hl2").isEmpty());
  document.setDevicePassword("hl2", "s3cret");
  EXPECT_EQ(document.devicePassword("hl2"), "s3cret");
  EXPECT_TRUE(document.devicePassword("spare").isEmpty());
  const plumb::SiteProject project = document.project("abc");
  EXPECT_TRUE(project.devices.isEmpty());  // the window adds the profiles' names, never these
}

TEST(SiteDocument, ListsEachSessionReviewedOnceTheLatestLast) {
  SiteDocument document;
  document.setReview("/a", reviewIn("Hall"), nullptr);
  EXPECT_TRUE(document.reviewMovedRoom());
  document.setReview("/a", reviewIn("Hall"), nullptr);  // a nudge applied: the same room
  EXPECT_FALSE(document.reviewMovedRoom());
  document.setReview("/b", reviewIn("Hall"), nullptr);
  EXPECT_TRUE(document.reviewMovedRoom());
  document.setReview("/a", reviewIn("Hall"), nullptr);
  EXPECT_EQ(document.sessionsReviewed(), (QStringList{"/b", "/a"}));
  EXPECT_EQ(document.sessionFolder(), "/a");
}

TEST(SiteDocument, TheSummaryFiguresAndThePoseComeFromTheTypedOutcome) {
  SiteDocument document;
  int changes = 0;
  QObject::connect(&document, &SiteDocument::reviewChanged, [&] { ++changes; });
  EXPECT_EQ(document.reviewPose(), Eigen::Matrix4d::Identity());
  document.startReview("/s", 1, false);  // aligned by hand in room 1
  document.setReview("/s", reviewIn("Kitchen", plumb::AlignmentMethod::ByHand), nullptr);
  SiteDocument::ReviewFigures f = document.reviewFigures();
  EXPECT_EQ(f.method, plumb::AlignmentMethod::ByHand);
  EXPECT_EQ(f.room, "Kitchen");
  EXPECT_DOUBLE_EQ(f.fitness, 0.9);
  EXPECT_DOUBLE_EQ(f.inlierRmseM, 0.012);
  EXPECT_DOUBLE_EQ(f.margin, 0.3);
  EXPECT_NEAR(f.translationSigmaM, 0.005, 1e-12);
  EXPECT_DOUBLE_EQ(document.reviewPose()(0, 3), 1.5);
  EXPECT_NEAR(document.nudgedPose(plumb::Vec3d(0.1, 0, 0), 0, 0, 0)(0, 3), 1.6, 1e-9);
  ASSERT_TRUE(document.timeline());
  EXPECT_EQ(document.timeline()->frames(), 0u);     // the outcome kept no recording
  document.startReview("/s", std::nullopt, false);  // the engine's registration again
  document.setReview("/s", reviewIn("Kitchen", plumb::AlignmentMethod::Markers), nullptr);
  EXPECT_EQ(document.reviewFigures().method, plumb::AlignmentMethod::Markers);
  document.clearReview();
  EXPECT_FALSE(document.review());
  EXPECT_EQ(document.reviewPose(), Eigen::Matrix4d::Identity());
  EXPECT_EQ(changes, 3);
}

}  // namespace
