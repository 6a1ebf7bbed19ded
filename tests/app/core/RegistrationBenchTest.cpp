// Where the registration bench puts its trials: in the rooms people work in (the IfcSpaces the
// workspaces lie in), each space once, in the workspace that holds most of it.

#include <gtest/gtest.h>

#include <algorithm>

#include "core/RegistrationBench.h"

namespace plumb {
namespace {

PackWorkspace workspaceIn(std::vector<PackSpaceLink> spaces) {
  PackWorkspace w;
  w.spaces = std::move(spaces);
  return w;
}

TEST(TrialRooms, EachSpaceOnceInTheWorkspaceHoldingMostOfIt) {
  Pack pack;
  pack.workspaces.push_back(workspaceIn({}));  // under the roof: no space
  pack.workspaces.push_back(workspaceIn({{"k", "5", "Kitchen", 40}, {"g", "7", "Gallery", 10}}));
  pack.workspaces.push_back(workspaceIn({{"g", "7", "Gallery", 90}}));
  pack.workspaces.push_back(workspaceIn({{"b", "3", "Bath", 12}}));
  pack.workspaces.push_back(workspaceIn({}));  // a shaft
  std::vector<int> rooms = trialRooms(pack);
  std::sort(rooms.begin(), rooms.end());
  EXPECT_EQ(rooms, (std::vector<int>{1, 2, 3}));
}

TEST(TrialRooms, EveryWorkspaceWhenTheModelHasNoSpaces) {
  Pack pack;
  pack.workspaces.resize(4);
  EXPECT_EQ(trialRooms(pack), (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace plumb
