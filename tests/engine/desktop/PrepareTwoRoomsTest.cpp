// Site preparation on a hand-built two-room model: workspaces, IfcSpace links, inner shells,
// and a pipe hidden inside a wall that must never appear in the pack.

#include <gtest/gtest.h>

#include <set>

#include "BoxModels.h"
#include "ShellChecks.h"
#include "desktop/eval/WorkspaceScore.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/raycast/RayScene.h"
#include "headset/features/Fpfh.h"

namespace plumb {
namespace {

class TwoRooms : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new Model(test::twoRoomModel(/*hiddenPipe=*/true));
    PackParameters p;
    preparation_ = new SitePreparation(prepareSite(*model_, p));
  }
  static void TearDownTestSuite() {
    delete preparation_;
    delete model_;
  }
  static Model* model_;
  static SitePreparation* preparation_;
};

Model* TwoRooms::model_ = nullptr;
SitePreparation* TwoRooms::preparation_ = nullptr;

TEST_F(TwoRooms, FindsTwoWorkspacesNamedAfterTheirSpaces) {
  const Pack& pack = preparation_->pack;
  ASSERT_EQ(pack.workspaces.size(), 2u);
  std::set<std::string> names;
  for (const PackWorkspace& ws : pack.workspaces) names.insert(ws.name);
  EXPECT_EQ(names, (std::set<std::string>{"A101 Office", "A102 Kitchen"}));
  const WorkspaceScore score = scoreAgainstSpaces(*preparation_, *model_);
  EXPECT_GT(score.adjustedRand, 0.95);
  EXPECT_EQ(score.roomsSeen, 2u);
}

TEST_F(TwoRooms, ProbesAreInNavigableSpaceOnly) {
  const ProbeField& f = preparation_->probes;
  for (std::size_t i = 0; i < f.positions.size(); ++i) {
    if (f.status[i] != ProbeStatus::Navigable) continue;
    const Vec3f& p = f.positions[i];
    EXPECT_TRUE(p.z() > 0.19f && p.z() < 2.51f) << p.transpose();
    const bool inA = p.x() > 0.19f && p.x() < 3.81f;
    const bool inB = p.x() > 4.39f && p.x() < 8.01f;
    const bool inDoor = p.x() >= 3.8f && p.x() <= 4.4f && p.y() > 1.69f && p.y() < 2.21f;
    EXPECT_TRUE(inA || inB || inDoor) << p.transpose();
    EXPECT_TRUE(p.y() > 0.19f && p.y() < 3.81f) << p.transpose();
  }
  EXPECT_GT(f.navigableCount(), 100u);
}

TEST_F(TwoRooms, ShellsAreInnerShellsWithoutHiddenElements) {
  const Model& model = *model_;
  std::uint32_t pipe = 0;
  for (std::uint32_t e = 0; e < model.elements.size(); ++e)
    if (model.elements[e].type == "IfcPipeSegment") pipe = e;
  std::size_t total = 0;
  for (const PackWorkspace& ws : preparation_->pack.workspaces) {
    for (const PackLevel& level : ws.levels) {
      ASSERT_EQ(level.points.size(), level.normals.size());
      for (std::uint32_t element : level.elements)
        EXPECT_NE(element, pipe) << "a hidden pipe point reached the pack";
      total += level.points.size();
    }
  }
  ASSERT_GT(total, 1000u);
  EXPECT_GE(test::checkInnerShells(model, preparation_->pack).share(), 0.99);
}

TEST_F(TwoRooms, LevelsAndFeaturesAreComplete) {
  for (const PackWorkspace& ws : preparation_->pack.workspaces) {
    const PackLevel& base = ws.level(PackLevelId::Base);
    const PackLevel& fine = ws.level(PackLevelId::Fine);
    const PackLevel& coarse = ws.level(PackLevelId::Coarse);
    EXPECT_GT(base.points.size(), fine.points.size());
    EXPECT_GT(fine.points.size(), coarse.points.size());
    EXPECT_TRUE(base.fpfh.empty());
    EXPECT_EQ(fine.fpfh.size(), fine.points.size() * 33);
    EXPECT_EQ(coarse.fpfh.size(), coarse.points.size() * 33);
    EXPECT_FLOAT_EQ(coarse.fpfhRadiusM, 5 * 0.30f);
    double sum = 0;
    for (int b = 0; b < 33; ++b) sum += fine.fpfh[std::size_t(b)] / kFpfhQuantaPerUnit;
    // Three 11-bin histograms of 100 each, each bin stored to within half a byte step.
    EXPECT_NEAR(sum, 300.0, 33 * 0.5 / kFpfhQuantaPerUnit);
  }
}

TEST(Prepare, ModelWithoutEnclosureIsNotABuilding) {
  ModelBuilder b;
  test::addBoxElement(b, "IfcBuildingElementProxy", "Lonely box", {0, 0, 0}, {1, 1, 1});
  const Model model = b.build("box.glb", "gltf");
  try {
    prepareSite(model, PackParameters{});
    FAIL() << "a lone box was prepared";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotABuilding);
    EXPECT_EQ(e.path(), "box.glb");
  }
}

TEST(Prepare, CancellationStopsTheWork) {
  const Model model = test::twoRoomModel(false);
  std::atomic<bool> cancel{false};
  Progress progress;
  progress.cancel = &cancel;
  int reports = 0;
  progress.report = [&](const std::string&, double) {
    if (++reports == 3) cancel = true;
  };
  try {
    prepareSite(model, PackParameters{}, progress);
    FAIL() << "cancellation was ignored";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
  }
}

TEST(Prepare, SameSeedSameResult) {
  const Model model = test::twoRoomModel(false);
  PackParameters p;
  p.rays = 50;
  const SitePreparation a = prepareSite(model, p);
  const SitePreparation b = prepareSite(model, p);
  ASSERT_EQ(a.pack.workspaces.size(), b.pack.workspaces.size());
  for (std::size_t w = 0; w < a.pack.workspaces.size(); ++w) {
    EXPECT_EQ(a.pack.workspaces[w].level(PackLevelId::Base).points,
              b.pack.workspaces[w].level(PackLevelId::Base).points);
    EXPECT_EQ(a.pack.workspaces[w].level(PackLevelId::Fine).fpfh,
              b.pack.workspaces[w].level(PackLevelId::Fine).fpfh);
  }
}

}  // namespace
}  // namespace plumb
