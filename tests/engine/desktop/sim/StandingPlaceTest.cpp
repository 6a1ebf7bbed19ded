// Where the simulated wearer stands: on a floor, never on the furniture. A table or a bed under a
// probe looked like a floor to the simulator, which then put the eyes 10 cm under the ceiling
// (duplex B102: the true pose's coverage fell to 0.5 and the sweep was refused).

#include <gtest/gtest.h>

#include <cmath>

#include "desktop/prep/SitePreparation.h"
#include "desktop/sim/SensorSimulator.h"
#include "engine/desktop/BoxModels.h"

namespace plumb {
namespace {

TEST(StandingPlace, TheWearerStandsOnTheFloorNotOnATableOrABed) {
  // A 2.4 x 2.4 m table top at 0.72-0.76 m over the middle of the west room, a bed in the east.
  const Model model = test::twoRoomModel(false, [](ModelBuilder& b) {
    test::addBoxElement(b, "IfcFurniture", "Table", {0.8, 0.8, 0.72}, {3.2, 3.2, 0.76});
    test::addBoxElement(b, "IfcFurniture", "Bed", {4.6, 0.4, 0.0}, {6.6, 3.6, 0.5});
  });
  const SitePreparation prep = prepareSite(model, PackParameters{});
  int standingOnFloor = 0;
  for (std::size_t w = 0; w < prep.pack.workspaces.size(); ++w) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      SimulationOptions options;
      options.workspace = int(w);
      options.seed = seed;
      const Simulation sim = simulateSweep(model, prep.pack, options);
      EXPECT_NEAR(sim.truth.standingBim.z(), 0.0, 0.01)
          << "workspace " << w << " seed " << seed << " stands at (" << sim.truth.standingBim.x()
          << ", " << sim.truth.standingBim.y() << ", " << sim.truth.standingBim.z() << ")";
      standingOnFloor += std::fabs(sim.truth.standingBim.z()) < 0.01 ? 1 : 0;
    }
  }
  std::printf("%d of %d standing points on the floor\n", standingOnFloor,
              int(5 * prep.pack.workspaces.size()));
}

}  // namespace
}  // namespace plumb
