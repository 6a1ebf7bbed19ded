// Workspace edits applied to a pack: renamed, left out, and written packs that read back.

#include "core/WorkspaceEdits.h"

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "desktop/pack/PackWriter.h"
#include "desktop/prep/SitePreparer.h"
#include "engine/desktop/BoxModels.h"
#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"

namespace {

plumb::Pack threeRooms() {
  plumb::Pack pack;
  for (const char* name : {"A", "B", "C"}) {
    plumb::PackWorkspace w;
    w.name = name;
    w.probes = {plumb::Vec3f(1, 2, 1.5f)};
    for (auto& level : w.levels) {
      level.voxelM = 0.1f;
      level.points = {plumb::Vec3f(0, 0, 0), plumb::Vec3f(1, 0, 0)};
      level.normals = {plumb::Vec3f(0, 0, 1), plumb::Vec3f(0, 0, 1)};
      level.elements = {0, 0};
    }
    w.boundsMax = plumb::Vec3f(1, 1, 1);
    pack.workspaces.push_back(w);
  }
  pack.elements.push_back({"0000000000000000000001", "IfcWall", "Wall", "Level 0"});
  return pack;
}

TEST(WorkspaceEdits, RenamesAndLeavesOutKeepingTheOrder) {
  plumb::WorkspaceEdits edits;
  edits.names[2] = "Lobby";
  edits.excluded.insert(1);
  plumb::Pack rooms = threeRooms();
  for (int w : {1, 2}) {
    plumb::PackMarker m;
    m.id = "M0" + std::to_string(w);
    m.workspace = w;
    m.T_bim_from_marker =
        plumb::markerFrameOnSurface(plumb::Vec3d(0, 0, 1.5), plumb::Vec3d(1, 0, 0), 0.15);
    rooms.markers.push_back(m);
  }
  const plumb::Pack edited = plumb::applyWorkspaceEdits(rooms, edits);
  ASSERT_EQ(edited.markers.size(), 2u);
  EXPECT_EQ(edited.markers[0].workspace, -1);  // its room was left out
  EXPECT_EQ(edited.markers[1].workspace, 1);   // renumbered with its room
  ASSERT_EQ(edited.workspaces.size(), 2u);
  EXPECT_EQ(edited.workspaces[0].name, "A");
  EXPECT_EQ(edited.workspaces[1].name, "Lobby");
  // Written and read back, verified.
  const plumb::test::TempDir dir;
  plumb::writePackFile(edited, dir.file("edited.plumbpack"));
  const plumb::Pack back = plumb::readPackFile(dir.file("edited.plumbpack"));
  ASSERT_EQ(back.workspaces.size(), 2u);
  EXPECT_EQ(back.workspaces[1].name, "Lobby");
}

TEST(WorkspaceEdits, RefusesImpossibleEdits) {
  plumb::WorkspaceEdits all;
  all.excluded = {0, 1, 2};
  EXPECT_THROW(plumb::applyWorkspaceEdits(threeRooms(), all), plumb::Error);
  plumb::WorkspaceEdits outOfRange;
  outOfRange.names[7] = "X";
  EXPECT_THROW(plumb::applyWorkspaceEdits(threeRooms(), outOfRange), plumb::Error);
  plumb::WorkspaceEdits empty;
  empty.names[0] = "";
  EXPECT_THROW(plumb::applyWorkspaceEdits(threeRooms(), empty), plumb::Error);
}

TEST(WorkspaceEdits, ARegroupingMovesNamesAndExclusionsToTheirNewIndices) {
  using Kind = plumb::WorkspaceRegrouping::Kind;
  plumb::WorkspaceEdits edits;
  edits.names = {{0, "A"}, {1, "B"}, {3, "D"}};
  edits.excluded = {1, 3};
  const plumb::WorkspaceEdits merged = plumb::withRegrouping(edits, {Kind::Merge, 1, 2}, 4);
  ASSERT_EQ(merged.regroupings.size(), 1u);
  EXPECT_EQ(merged.names, (std::map<int, std::string>{{0, "A"}, {1, "B"}, {2, "D"}}));
  EXPECT_EQ(merged.excluded, (std::set<int>{2}));  // the merged workspace is included
  const plumb::WorkspaceEdits split = plumb::withRegrouping(merged, {Kind::Split, 0, 0}, 3);
  EXPECT_EQ(split.regroupings.size(), 2u);
  EXPECT_EQ(split.names, (std::map<int, std::string>{{2, "B"}, {3, "D"}}));
  EXPECT_EQ(split.excluded, (std::set<int>{3}));
  EXPECT_THROW(plumb::withRegrouping(edits, {Kind::Merge, 2, 2}, 4), plumb::Error);
  EXPECT_THROW(plumb::withRegrouping(edits, {Kind::Split, 4, 0}, 4), plumb::Error);
}

TEST(WorkspaceEdits, MergeAndSplitRebuildOnlyTheWorkspacesTheyChange) {
  using Kind = plumb::WorkspaceRegrouping::Kind;
  const plumb::Model model = plumb::test::twoRoomModel(false);
  plumb::SitePreparer preparer(model);
  plumb::PackParameters parameters;
  parameters.rays = 60;
  const plumb::Pack pack = preparer.prepare(parameters).pack;
  ASSERT_EQ(pack.workspaces.size(), 2u);

  plumb::WorkspaceEdits edits = plumb::withRegrouping({}, {Kind::Merge, 0, 1}, 2);
  edits.names[0] = "Ground floor";
  const plumb::Pack merged = plumb::applyWorkspaceEdits(pack, edits, &preparer);
  ASSERT_EQ(merged.workspaces.size(), 1u);
  EXPECT_EQ(merged.workspaces[0].name, "Ground floor");
  EXPECT_EQ(merged.workspaces[0].probes.size(),
            pack.workspaces[0].probes.size() + pack.workspaces[1].probes.size());
  EXPECT_EQ(preparer.lastReuse().shellProbesCast, 0u);  // every ray was cast already

  // Split again: two workspaces, one per room, and the edits survive a pack round trip.
  edits = plumb::withRegrouping(edits, {Kind::Split, 0, 0}, 1);
  const plumb::Pack split = plumb::applyWorkspaceEdits(pack, edits, &preparer);
  ASSERT_EQ(split.workspaces.size(), 2u);
  ASSERT_FALSE(split.workspaces[0].spaces.empty());
  ASSERT_FALSE(split.workspaces[1].spaces.empty());
  EXPECT_NE(split.workspaces[0].spaces.front().name, split.workspaces[1].spaces.front().name);
  const plumb::test::TempDir dir;
  plumb::writePackFile(split, dir.file("split.plumbpack"));
  EXPECT_EQ(plumb::readPackFile(dir.file("split.plumbpack")).workspaces.size(), 2u);

  // Without the model, or with another one, a regrouping is refused.
  EXPECT_THROW(plumb::applyWorkspaceEdits(pack, edits), plumb::Error);
  plumb::Pack foreign = pack;
  foreign.origin.x() += 10;
  try {
    plumb::applyWorkspaceEdits(foreign, edits, &preparer);
    ADD_FAILURE() << "a pack of another model was regrouped";
  } catch (const plumb::Error& e) {
    EXPECT_EQ(e.code(), plumb::ErrorCode::InvalidArgument);
    EXPECT_NE(e.detail().find("another model"), std::string::npos) << e.detail();
  }
}

}  // namespace
