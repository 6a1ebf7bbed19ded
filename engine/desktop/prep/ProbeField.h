#pragma once
// Step 1-2 of METHOD.md section 1: coarse cells with the geometry-presence filter, then probes on
// the fine lattice inside the kept cells, each classified as navigable or not.

#include <cstdint>
#include <vector>

#include "desktop/prep/SpaceContainment.h"
#include "desktop/raycast/RayScene.h"
#include "headset/common/Progress.h"
#include "headset/pack/Pack.h"

namespace plumb {

enum class ProbeStatus : std::uint8_t {
  Navigable,    ///< In open space inside the building envelope.
  InsideSolid,  ///< Most sight lines meet back faces: the probe is inside an element.
  Outside,      ///< Sight lines escape: the probe is outside the envelope.
  TooClose,     ///< Within the clearance of a surface.
};

struct ProbeField {
  std::vector<Vec3f> positions;  ///< Every candidate probe, relative to the model origin.
  std::vector<ProbeStatus> status;
  std::vector<Eigen::Vector3i> lattice;  ///< Integer lattice coordinates of each candidate.
  std::size_t cellsTotal = 0;
  std::size_t cellsKept = 0;           ///< Coarse cells that hold geometry.
  std::vector<Vec3f> keptCellCorners;  ///< The lowest corner of each kept cell.
  float cellM = 0;                     ///< The edge of a cell (the grid).

  std::size_t navigableCount() const;
};

/// Places and classifies probes. `scene` is the model's ray scene (relative to its origin).
/// Inside an IfcSpace of `spaces`, a sight line that leaves the building geometry (a model with
/// walls but no slabs, say) stops at the space's boundary instead of counting as an escape.
ProbeField placeProbes(const TriangleMesh& mesh, const RayScene& scene,
                       const PackParameters& parameters, const Progress& progress,
                       const SpaceContainment& spaces);

}  // namespace plumb
