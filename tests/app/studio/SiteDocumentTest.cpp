// Plumb Studio's site document without a display: what a project and the demo open next, the
// model a project expects, the room aligned in by hand and the sessions reviewed.

#include "studio/document/SiteDocument.h"

#include <gtest/gtest.h>

#include <QFile>

#include "TestSupport.h"

namespace {

using plumb::studio::SiteDocument;
using Kind = SiteDocument::NextStep::Kind;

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
  EXPECT_TRUE(document.setModel(project.modelPath, "abc"));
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

TEST(SiteDocument, AProjectWhosePackIsGoneOpensNoPackAndAChangedModelIsSaidOnce) {
  plumb::SiteProject project;
  project.packPath = "/no/such/site.plumbpack";
  project.modelSha256 = "abc";
  SiteDocument document;
  document.projectOpened(project, "/tmp/site.plumbsite");
  EXPECT_TRUE(document.packPath().isEmpty());
  EXPECT_FALSE(document.setModel("/tmp/model.glb", "other"));
  EXPECT_TRUE(document.setModel("/tmp/model.glb", "other"));  // asked once
}

TEST(SiteDocument, TheDemoReviewsItsSessionOnceTheModelIsIn) {
  SiteDocument document;
  document.demoOpened("/demo/site.plumbpack", "/demo/session");
  EXPECT_EQ(document.packPath(), "/demo/site.plumbpack");
  const SiteDocument::NextStep next = document.takeStepAfterModel();
  EXPECT_EQ(next.kind, Kind::OpenSession);
  EXPECT_EQ(next.path, "/demo/session");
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

TEST(SiteDocument, ListsEachSessionReviewedOnceTheLatestLast) {
  SiteDocument document;
  document.reviewDone("/a");
  document.reviewDone("/b");
  document.reviewDone("/a");
  EXPECT_EQ(document.sessionsReviewed(), (QStringList{"/b", "/a"}));
  EXPECT_EQ(document.sessionFolder(), "/a");
}

}  // namespace
