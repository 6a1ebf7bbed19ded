// The rooms' base levels kept between registrations (WorkspaceBaseCache): bounded in bytes, the
// least recently used going first, the last one read always kept.

#include <gtest/gtest.h>

#include <random>

#include "headset/registration/WorkspaceIndex.h"

namespace plumb {
namespace {

/// A pack of `rooms` workspaces whose base levels (in memory) have `points[i]` points each.
Pack packOfRooms(const std::vector<std::size_t>& points) {
  Pack pack;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 4.0f);
  for (std::size_t size : points) {
    PackWorkspace ws;
    PackLevel& base = ws.level(PackLevelId::Base);
    for (std::size_t i = 0; i < size; ++i) base.points.emplace_back(u(rng), u(rng), 0.0f);
    pack.workspaces.push_back(std::move(ws));
  }
  return pack;
}

TEST(WorkspaceBaseCache, KeepsWhatFitsItsBudgetMostRecentFirst) {
  const Pack pack = packOfRooms({20000, 20000, 20000, 60000});
  const std::size_t oneRoom = loadWorkspaceBase(pack, nullptr, 0, 0.1f)->memoryBytes();
  ASSERT_GT(oneRoom, 20000u * 16);
  WorkspaceBaseCache cache(2 * oneRoom + oneRoom / 2);  // two small rooms fit, not three
  const auto first = cache.get(pack, nullptr, 0, 0.1f);
  EXPECT_EQ(cache.get(pack, nullptr, 0, 0.1f), first) << "a room read again comes from the cache";
  cache.get(pack, nullptr, 1, 0.1f);
  EXPECT_LE(cache.heldBytes(), 2 * oneRoom + oneRoom / 2);
  cache.get(pack, nullptr, 0, 0.1f);  // room 0 used last: room 1 is the least recent
  cache.get(pack, nullptr, 2, 0.1f);
  EXPECT_LE(cache.heldBytes(), 2 * oneRoom + oneRoom / 2);
  EXPECT_EQ(cache.get(pack, nullptr, 0, 0.1f), first) << "the least recently used went first";
  // A room larger than the whole budget is still kept, alone: the next registration in it
  // does not read it again.
  const auto large = cache.get(pack, nullptr, 3, 0.1f);
  EXPECT_GT(cache.heldBytes(), 2 * oneRoom + oneRoom / 2);
  EXPECT_EQ(cache.heldBytes(), large->memoryBytes());
  EXPECT_EQ(cache.get(pack, nullptr, 3, 0.1f), large);
  EXPECT_NE(cache.get(pack, nullptr, 0, 0.1f), first) << "room 0 was read again";
}

}  // namespace
}  // namespace plumb
