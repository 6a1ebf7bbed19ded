#pragma once
// The whole of METHOD.md section 1: from a model to a registration pack.
// This is the function `plumb prepare` and Plumb Studio's pack builder both call.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "desktop/model/Model.h"
#include "desktop/prep/ProbeField.h"
#include "headset/common/Progress.h"
#include "headset/pack/Pack.h"

namespace plumb {

struct StageTime {
  std::string stage;
  double seconds = 0;
};

struct SitePreparation {
  Pack pack;
  ProbeField probes;                           ///< Every candidate probe with its status.
  std::vector<std::int32_t> workspaceOfProbe;  ///< Per candidate; -1 when discarded.
  std::vector<bool>
      standingProbe;  ///< Per candidate: navigable with a floor within standing height.
  std::vector<StageTime> stages;
  std::uint64_t raysCast = 0;
  double raySeconds = 0;  ///< Wall time of the ray-casting stages.
  std::size_t sightLinesTested = 0;
  std::size_t sightLinesVisible = 0;

  double raysPerSecond() const { return raySeconds > 0 ? double(raysCast) / raySeconds : 0; }
};

/// Runs probes, visibility, workspaces, IfcSpace links, shells, decimation, normals and FPFH.
/// Throws Error(NotABuilding) when the model encloses no navigable space, and
/// Error(Cancelled) when `progress` is cancelled.
SitePreparation prepareSite(const Model& model, const PackParameters& parameters,
                            const Progress& progress = {});

}  // namespace plumb
