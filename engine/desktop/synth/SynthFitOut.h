#pragma once
// Fit-out of the synthetic building plan: everything that is not a wall or a slab.
//
// - Window panes (IfcWindow): 0.02 m glass in the middle plane of each window opening.
// - Door leaves (IfcDoor): 0.04 m panels standing open at 90 degrees in a room, hinged at an edge
//   of the opening, for the doors that have one.
// - Columns (IfcColumn): against corridor walls every `columnSpacingMm`, against the facade of
//   some wide apartment rooms, and (lab) a grid in big rooms.
// - Furniture (IfcFurnishingElement) and machines (IfcBuildingElementProxy) by room use, inside
//   the room interior, clear of door swings, columns and each other; tall pieces also keep clear
//   of windows. Clutter boxes (IfcBuildingElementProxy "Box") on the floor or on tables/benches.
// - Lab: rectangular ducts (IfcDuctSegment) hanging below the ceiling along corridors.
// - With hidden elements: pipes (IfcPipeSegment) in the core of exterior walls and ducts
//   (IfcDuctSegment) in the core of the roof slab, at least 0.05 m from every face.

#include "desktop/synth/SynthPlan.h"
#include "desktop/synth/SynthRandom.h"

namespace plumb {
namespace synth {

/// Appends the fit-out of `plan` (rooms, doors and windows already laid out) to plan.fitOut.
void fitOutPlan(bool hiddenElements, SynthRandom& rng, Plan& plan);

}  // namespace synth
}  // namespace plumb
