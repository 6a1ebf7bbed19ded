// Every model in ../shared/data prepares into a pack, and on the IFC houses the workspaces
// match the IfcSpaces: adjusted Rand index against IfcSpace containment of the standing probes
// (the ones clustered; probes high in a void are assigned down their column, and a void that one
// IfcSpace claims over another room would count against a partition the clustering never made).

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "desktop/eval/WorkspaceScore.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/prep/SitePreparation.h"

namespace plumb {
namespace {

struct ModelCase {
  const char* file;
  double minAdjustedRand;  ///< Against IfcSpace containment; < 0 when the model has no spaces.
};

class PrepareShared : public ::testing::TestWithParam<ModelCase> {};

TEST_P(PrepareShared, PreparesAndMatchesRooms) {
  const ModelCase c = GetParam();
  PLUMB_REQUIRE_SHARED(path, c.file);
  const Model model = importModel(path);
  const SitePreparation prep = prepareSite(model, PackParameters{});
  ASSERT_FALSE(prep.pack.workspaces.empty());
  std::size_t points = 0;
  for (const PackWorkspace& ws : prep.pack.workspaces) {
    EXPECT_FALSE(ws.name.empty());
    points += ws.level(PackLevelId::Base).points.size();
    EXPECT_EQ(ws.level(PackLevelId::Coarse).fpfh.size(),
              ws.level(PackLevelId::Coarse).points.size() * 33);
  }
  EXPECT_GT(points, 1000u);
  const WorkspaceScore score = scoreAgainstSpaces(prep, model);
  std::printf(
      "%s: %zu workspaces, %zu spaces, ARI %.3f (standing probes %.3f) over %zu probes in %zu "
      "spaces\n",
      c.file, prep.pack.workspaces.size(), model.spaces.size(), score.adjustedRand,
      score.adjustedRandStanding, score.probesScored, score.roomsSeen);
  for (const PackWorkspace& ws : prep.pack.workspaces)
    std::printf("   %-40s %5zu probes\n", ws.name.c_str(), ws.probes.size());
  if (c.minAdjustedRand >= 0) {
    EXPECT_GE(score.adjustedRandStanding, c.minAdjustedRand);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedModels, PrepareShared,
                         ::testing::Values(ModelCase{"ifc/duplex.ifc", 0.80},
                                           ModelCase{"ifc/AC11-FZK-Haus-IFC.ifc", 0.80},
                                           ModelCase{"ifc/AC90R1-niedriha-V2-2x3.ifc", 0.80},
                                           ModelCase{"ifc/AC20-FZK-Haus.ifc", -1},
                                           ModelCase{"ifc/IfcOpenHouse_IFC4.ifc", -1},
                                           ModelCase{"ifc/example.ifc", -1},
                                           ModelCase{"ifc/revit_quantities.ifc", 0.80},
                                           ModelCase{"ifc/tested_sample_project.ifc", -1},
                                           ModelCase{"dae/small_house.world", -1}),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace plumb
