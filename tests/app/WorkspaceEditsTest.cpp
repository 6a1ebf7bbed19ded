// Workspace edits applied to a pack: renamed, left out, and written packs that read back.

#include "core/WorkspaceEdits.h"

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "desktop/pack/PackWriter.h"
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
  const plumb::Pack edited = plumb::applyWorkspaceEdits(threeRooms(), edits);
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

}  // namespace
