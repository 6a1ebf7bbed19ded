// Plumb Studio's project file (.plumbsite): saved and read back, paths kept relative to it,
// and bad files refused with errors that name them.

#include "core/SiteProject.h"

#include <gtest/gtest.h>

#include <QDir>
#include <fstream>

#include "TestSupport.h"
#include "headset/common/Error.h"

namespace {

TEST(SiteProject, RoundTripsWithPathsRelativeToTheProject) {
  const plumb::test::TempDir dir;
  const QString base = QString::fromStdString(dir.path().string());
  plumb::SiteProject project;
  project.modelPath = base + "/site/model.glb";
  project.modelSha256 = "abc123";
  project.packPath = base + "/site.plumbpack";
  project.parameters.probeM = 0.6;
  project.parameters.rays = 321;
  project.devices = QStringList{"hl2", "spare"};
  project.edits.regroupings = {{plumb::WorkspaceRegrouping::Kind::Merge, 0, 2},
                               {plumb::WorkspaceRegrouping::Kind::Split, 1, 0}};
  project.edits.names = {{0, "Kitchen"}, {3, "Hall"}};
  project.edits.excluded = {2};
  project.sessions = QStringList{base + "/sessions/2026-12-16-101500"};
  project.topicsPath = base + "/bcf/site-topics.bcf";
  const QString path = base + "/site.plumbsite";
  plumb::saveSiteProject(project, path);
  const std::string text = plumb::test::readFile(path.toStdString());
  EXPECT_NE(text.find("\"site/model.glb\""), std::string::npos) << text;
  const plumb::SiteProject back = plumb::loadSiteProject(path);
  EXPECT_EQ(back.modelPath, project.modelPath);
  EXPECT_EQ(back.modelSha256, project.modelSha256);
  EXPECT_EQ(back.packPath, project.packPath);
  EXPECT_DOUBLE_EQ(back.parameters.probeM, 0.6);
  EXPECT_EQ(back.parameters.rays, 321);
  EXPECT_EQ(back.devices, project.devices);
  EXPECT_EQ(back.sessions, project.sessions);
  EXPECT_EQ(back.topicsPath, project.topicsPath);
  EXPECT_NE(text.find("\"bcf/site-topics.bcf\""), std::string::npos) << text;
  EXPECT_EQ(back.edits.regroupings, project.edits.regroupings);
  EXPECT_EQ(back.edits.names, project.edits.names);
  EXPECT_EQ(back.edits.excluded, project.edits.excluded);
}

TEST(SiteProject, RefusesBadFilesNamingThem) {
  const plumb::test::TempDir dir;
  const auto expectError = [&](const std::string& content, plumb::ErrorCode code) {
    const std::string path = dir.file("bad.plumbsite");
    std::ofstream(path) << content;
    try {
      plumb::loadSiteProject(QString::fromStdString(path));
      ADD_FAILURE() << "accepted: " << content;
    } catch (const plumb::Error& e) {
      EXPECT_EQ(e.code(), code) << content;
      EXPECT_EQ(e.path(), path);
    }
  };
  expectError("not json", plumb::ErrorCode::FileUnreadable);
  expectError(R"({"something": 1})", plumb::ErrorCode::FileUnreadable);
  expectError(R"({"plumbSite": 99})", plumb::ErrorCode::UnsupportedVersion);
  expectError(R"({"plumbSite": 1, "parameters": {"probe": -3}})",
              plumb::ErrorCode::InvalidArgument);
  expectError(R"({"plumbSite": 1, "workspaceEdits": {"regroupings": [{"merge": [1]}]}})",
              plumb::ErrorCode::InvalidArgument);
  expectError(R"({"plumbSite": 1, "workspaceEdits": {"excluded": [-2]}})",
              plumb::ErrorCode::InvalidArgument);
  expectError(R"({"plumbSite": 1, "workspaceEdits": {"names": {"x": "Hall"}}})",
              plumb::ErrorCode::InvalidArgument);
  EXPECT_THROW(plumb::loadSiteProject(QString::fromStdString(dir.file("absent.plumbsite"))),
               plumb::Error);
}

}  // namespace
