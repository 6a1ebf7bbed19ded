#pragma once
// Walls and slabs of the synthetic building from its room interiors, by rasterising the plan.
//
// The rule: a plan point is building (slab) when it lies within `exteriorWallMm` of some room
// interior (a box distance), and wall when it is building but inside no interior. Two rooms whose
// interiors are an interior-wall thickness apart therefore get a wall of exactly that thickness
// between them, and every side facing outside gets an exterior wall; walls never overlap each
// other or a room. Openings remove z ranges from the wall cells they cover.
//
// Wall cells are grouped into walls: a cell whose wall extent across one axis is at most the
// exterior thickness belongs to the straight wall with that cross-extent; corner and junction
// cells join the thickest neighbouring wall. Boxes are maximal rectangles of cells with the same
// wall and the same openings, one box per solid z interval (a wall with a door becomes left,
// right and lintel boxes).
//
// The plan is processed in bands between `tileCutsY` (lines through courtyards), so the grid
// stays small for large buildings; a wall crossing a cut is joined back into one wall.

#include <vector>

#include "desktop/synth/SynthPlan.h"

namespace plumb {
namespace synth {

struct PlanOpening {
  MmRect plan;
  int z0Mm = 0, z1Mm = 0;
};

struct RasterInput {
  std::vector<MmRect> rooms;  ///< Interiors, pairwise disjoint.
  std::vector<PlanOpening> openings;
  std::vector<int> tileCutsY;  ///< Ascending; should not cross walls (works anyway, less tidy).
  int exteriorWallMm = 300;
  int wallHeightMm = 2700;
};

struct RasterWall {
  int thicknessMm = 0;  ///< Cross extent of the straight part.
  bool exterior = false;
  std::vector<MmBox> boxes;
};

struct RasterResult {
  std::vector<RasterWall> walls;
  std::vector<MmRect> footprint;  ///< Disjoint rectangles covering the building (for the slabs).
};

RasterResult rasterizePlan(const RasterInput& input);

}  // namespace synth
}  // namespace plumb
