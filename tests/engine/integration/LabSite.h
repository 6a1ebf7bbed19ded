#pragma once
// The generated lab (16 rooms) prepared into a pack once per test program: the as-designed
// building of the whole-chain tests.

#include "desktop/prep/SitePreparation.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/synth/BuildingSynth.h"

namespace plumb::test {

struct LabSite {
  SynthBuilding building;
  SitePreparation prep;
};

inline const LabSite& lab() {
  static const LabSite site = [] {
    SynthOptions options;
    options.kind = SynthKind::Lab;
    LabSite s{synthesizeBuilding(options), {}};
    s.prep = prepareSite(s.building.model, PackParameters{});
    return s;
  }();
  return site;
}

/// A standing sweep in `room` of a pack, its noise and standing point drawn from `seed`.
inline SimulationOptions sweepIn(int room, std::uint64_t seed) {
  SimulationOptions options;
  options.workspace = room;
  options.seed = seed;
  return options;
}

}  // namespace plumb::test
