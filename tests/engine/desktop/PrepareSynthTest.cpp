// On the generated buildings (the bundled sample and the benchmark building) the workspaces
// match the truth rooms: adjusted Rand index >= 0.90 between probe workspaces and rooms. The
// building goes through its files (GLB and truth.json) as a coordinator's would.

#include <gtest/gtest.h>

#include "ShellChecks.h"
#include "TestSupport.h"
#include "desktop/eval/WorkspaceScore.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/synth/BuildingSynth.h"
#include "desktop/synth/GlbWriter.h"
#include "desktop/synth/TruthWriter.h"

namespace plumb {
namespace {

WorkspaceScore prepareAndScore(SynthKind kind, std::uint64_t seed, std::size_t& rooms,
                               std::size_t& workspaces) {
  SynthOptions options;
  options.kind = kind;
  options.seed = seed;
  const SynthBuilding building = synthesizeBuilding(options);
  const test::TempDir dir;
  writeGlb(building.model, dir.file("model.glb"));
  writeTruthJson(building, dir.file("truth.json"));
  const Model model = importModel(dir.file("model.glb"));
  const SitePreparation prep = prepareSite(model, PackParameters{});
  rooms = building.rooms.size();
  workspaces = prep.pack.workspaces.size();
  const test::ShellCheck shells = test::checkInnerShells(model, prep.pack);
  std::printf("  inner shells: %.4f of %zu pack points within 2 mm of a front face\n",
              shells.share(), shells.points);
  EXPECT_GE(shells.share(), 0.99);
  // Pipes in wall cores and ducts in the roof slab ("...:Concealed ...") are hidden: no ray
  // may reach them.
  const auto concealed = [](const std::string& name) {
    return name.find(":Concealed") != std::string::npos;
  };
  std::size_t hiddenElements = 0, hiddenPoints = 0;
  for (const ModelElement& e : model.elements) hiddenElements += concealed(e.name) ? 1 : 0;
  for (const PackWorkspace& ws : prep.pack.workspaces)
    for (const PackLevel& level : ws.levels)
      for (std::uint32_t e : level.elements)
        hiddenPoints += concealed(prep.pack.elements[e].name) ? 1 : 0;
  EXPECT_GT(hiddenElements, 0u);
  EXPECT_EQ(hiddenPoints, 0u) << "points of concealed pipes or ducts reached the pack";
  return scoreAgainstRooms(prep, prep.pack.origin, readTruthRooms(dir.file("truth.json")));
}

TEST(PrepareSynth, LabWorkspacesMatchRooms) {
  for (std::uint64_t seed : {1u, 7u}) {
    std::size_t rooms = 0, workspaces = 0;
    const WorkspaceScore score = prepareAndScore(SynthKind::Lab, seed, rooms, workspaces);
    std::printf("lab seed %llu: %zu rooms -> %zu workspaces, ARI %.3f over %zu probes\n",
                static_cast<unsigned long long>(seed), rooms, workspaces, score.adjustedRand,
                score.probesScored);
    EXPECT_EQ(rooms, 16u);
    EXPECT_EQ(score.roomsSeen, rooms);
    EXPECT_GE(score.adjustedRand, 0.90);
  }
}

TEST(PrepareSynth, ApartmentWorkspacesMatchRooms) {
  std::size_t rooms = 0, workspaces = 0;
  const WorkspaceScore score = prepareAndScore(SynthKind::Apartment, 1, rooms, workspaces);
  std::printf("apartment: %zu rooms -> %zu workspaces, ARI %.3f over %zu probes\n", rooms,
              workspaces, score.adjustedRand, score.probesScored);
  EXPECT_EQ(rooms, 94u);
  EXPECT_EQ(score.roomsSeen, rooms);
  EXPECT_GE(score.adjustedRand, 0.90);
}

}  // namespace
}  // namespace plumb
