// The staged preparer: a change of parameters recomputes only the stages it affects, and a
// merged or split workspace reuses the rays already cast, with the same result as a pack
// prepared that way from scratch.

#include <gtest/gtest.h>

#include <algorithm>

#include "BoxModels.h"
#include "desktop/prep/SitePreparer.h"
#include "headset/pack/PackFormat.h"

namespace plumb {
namespace {

PackParameters quick() {
  PackParameters p;
  p.rays = 60;
  return p;
}

/// The probes of the two rooms, the first room's first: the probes of the two merged.
std::vector<Vec3f> probesOfBothRooms(const Pack& pack) {
  std::vector<Vec3f> both = pack.workspaces[0].probes;
  both.insert(both.end(), pack.workspaces[1].probes.begin(), pack.workspaces[1].probes.end());
  return both;
}

std::vector<Vec3f> sorted(std::vector<Vec3f> v) {
  std::sort(v.begin(), v.end(), [](const Vec3f& a, const Vec3f& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return v;
}

TEST(SitePreparer, AParameterChangeRecomputesOnlyTheStagesItAffects) {
  const Model model = test::twoRoomModel(false);
  SitePreparer preparer(model);
  PackParameters p = quick();
  const SitePreparation first = preparer.prepare(p);
  ASSERT_EQ(first.pack.workspaces.size(), 2u);
  EXPECT_FALSE(preparer.lastReuse().probes);
  EXPECT_EQ(preparer.lastReuse().workspacesBuilt, 2u);
  EXPECT_GT(preparer.lastReuse().shellProbesCast, 100u);

  // Same parameters: nothing is cast or computed again, and the pack is the same.
  const SitePreparation again = preparer.prepare(p);
  EXPECT_TRUE(preparer.lastReuse().probes);
  EXPECT_TRUE(preparer.lastReuse().visibility);
  EXPECT_EQ(preparer.lastReuse().shellProbesCast, 0u);
  EXPECT_EQ(preparer.lastReuse().workspacesReused, 2u);
  EXPECT_EQ(again.raysCast, 0u);
  EXPECT_EQ(again.pack.workspaces[1].level(PackLevelId::Fine).fpfh,
            first.pack.workspaces[1].level(PackLevelId::Fine).fpfh);

  // Features only: no ray is cast, levels and features are recomputed.
  p.fpfhRadiusFactor = 4.0;
  const SitePreparation features = preparer.prepare(p);
  EXPECT_EQ(features.raysCast, 0u);
  EXPECT_EQ(preparer.lastReuse().workspacesBuilt, 2u);
  EXPECT_FLOAT_EQ(features.pack.workspaces[0].level(PackLevelId::Fine).fpfhRadiusM, 4 * 0.15f);
  EXPECT_EQ(features.pack.workspaces[0].level(PackLevelId::Base).points,
            first.pack.workspaces[0].level(PackLevelId::Base).points);

  // Grouping only: probes and sight lines are kept.
  p.clusterResolution = 1.1;
  preparer.layout(p);
  EXPECT_TRUE(preparer.lastReuse().probes);
  EXPECT_TRUE(preparer.lastReuse().visibility);

  // Probe spacing: everything from the probes on.
  p.probeM = 0.4;
  const SitePreparation finer = preparer.prepare(p);
  EXPECT_FALSE(preparer.lastReuse().probes);
  EXPECT_FALSE(preparer.lastReuse().visibility);
  EXPECT_GT(finer.probes.navigableCount(), first.probes.navigableCount());

  // The result does not depend on what was cached: a fresh preparer gives the same pack.
  SitePreparer fresh(model);
  const SitePreparation direct = fresh.prepare(p);
  ASSERT_EQ(direct.pack.workspaces.size(), finer.pack.workspaces.size());
  for (std::size_t w = 0; w < direct.pack.workspaces.size(); ++w)
    EXPECT_EQ(direct.pack.workspaces[w].level(PackLevelId::Coarse).fpfh,
              finer.pack.workspaces[w].level(PackLevelId::Coarse).fpfh);
}

TEST(SitePreparer, ThePreparedPackCarriesTheFormatVersionItIsWrittenIn) {
  const Model model = test::twoRoomModel(false);
  SitePreparer preparer(model);
  const SitePreparation prepared = preparer.prepare(quick());
  EXPECT_EQ(prepared.pack.formatVersion, int(kPackFormatVersion));
}

TEST(SitePreparer, AMergedWorkspaceCastsNoRayAndEqualsTheUnionBuiltFromScratch) {
  const Model model = test::twoRoomModel(false);
  SitePreparer preparer(model);
  const PackParameters p = quick();
  const SitePreparation prep = preparer.prepare(p);
  ASSERT_EQ(prep.pack.workspaces.size(), 2u);
  const std::vector<Vec3f> both = probesOfBothRooms(prep.pack);

  const PackWorkspace merged = preparer.buildWorkspace(both, p, 0);
  EXPECT_EQ(preparer.lastReuse().shellProbesCast, 0u);
  EXPECT_EQ(preparer.lastReuse().shellProbesReused, both.size());
  EXPECT_EQ(preparer.lastReuse().workspacesBuilt, 1u);
  EXPECT_EQ(merged.spaces.size(), 2u);  // it lies in both IfcSpaces
  EXPECT_EQ(merged.name, "A101 Office + A102 Kitchen");

  SitePreparer fresh(model);
  const PackWorkspace scratch = fresh.buildWorkspace(both, p, 0);
  EXPECT_EQ(fresh.lastReuse().shellProbesCast, both.size());
  EXPECT_EQ(scratch.level(PackLevelId::Base).points, merged.level(PackLevelId::Base).points);
  EXPECT_EQ(scratch.level(PackLevelId::Fine).fpfh, merged.level(PackLevelId::Fine).fpfh);
  // The merged shell holds both rooms: more base points than either, no more than both.
  const std::size_t a = prep.pack.workspaces[0].level(PackLevelId::Base).points.size();
  const std::size_t b = prep.pack.workspaces[1].level(PackLevelId::Base).points.size();
  const std::size_t m = merged.level(PackLevelId::Base).points.size();
  EXPECT_GT(m, std::max(a, b));
  EXPECT_LE(m, a + b);
}

TEST(SitePreparer, SplittingTheMergedRoomsFindsTheTwoRoomsAgain) {
  const Model model = test::twoRoomModel(false);
  SitePreparer preparer(model);
  const PackParameters p = quick();
  const SitePreparation prep = preparer.prepare(p);
  ASSERT_EQ(prep.pack.workspaces.size(), 2u);
  const std::vector<Vec3f> both = probesOfBothRooms(prep.pack);
  const auto parts = preparer.splitProbes(both, p);
  ASSERT_FALSE(parts[0].empty());
  ASSERT_FALSE(parts[1].empty());
  EXPECT_EQ(parts[0].size() + parts[1].size(), both.size());
  EXPECT_GE(parts[0].size(), parts[1].size());
  // Every probe lands with the others of its room (the door's probes may go either way).
  std::size_t matched = 0;
  for (int k = 0; k < 2; ++k) {
    const std::vector<Vec3f> part = sorted(parts[std::size_t(k)]);
    std::size_t best = 0;
    for (const PackWorkspace& ws : prep.pack.workspaces) {
      const std::vector<Vec3f> room = sorted(ws.probes);
      std::vector<Vec3f> common;
      std::set_intersection(part.begin(), part.end(), room.begin(), room.end(),
                            std::back_inserter(common), [](const Vec3f& a, const Vec3f& b) {
                              return std::lexicographical_compare(a.data(), a.data() + 3, b.data(),
                                                                  b.data() + 3);
                            });
      best = std::max(best, common.size());
    }
    matched += best;
  }
  EXPECT_GE(double(matched), 0.95 * double(both.size()));
  // Both rooms are split out, each into a part of its own.
  const PackWorkspace first = preparer.buildWorkspace(parts[0], p, 0);
  const PackWorkspace second = preparer.buildWorkspace(parts[1], p, 1);
  EXPECT_EQ(preparer.lastReuse().shellProbesCast, 0u);
  EXPECT_NE(first.spaces.front().name, second.spaces.front().name);
}

TEST(SitePreparer, AnOpenRoomIsStillSplitInTwoAndOneProbeIsRefused) {
  const Model model = test::twoRoomModel(false);
  SitePreparer preparer(model);
  const PackParameters p = quick();
  const SitePreparation prep = preparer.prepare(p);
  const std::vector<Vec3f>& room = prep.pack.workspaces[0].probes;
  const auto parts = preparer.splitProbes(room, p);
  EXPECT_EQ(parts[0].size() + parts[1].size(), room.size());
  EXPECT_FALSE(parts[1].empty());
  EXPECT_THROW(preparer.splitProbes({room.front()}, p), Error);
}

}  // namespace
}  // namespace plumb
