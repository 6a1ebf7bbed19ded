#pragma once
// Sites that differ from their model, drawn at random for the registration benchmark: a wall
// built off its design position, an element missing, and clutter standing in the room. Found
// from the geometry alone, so that it works for any format (IFC types are not needed).

#include <cstdint>

#include "desktop/model/Model.h"
#include "desktop/sim/AsBuiltScene.h"
#include "headset/pack/Pack.h"

namespace plumb {

/// The elements of `model` near `workspace` (their bounds within 0.3 m of its bounds): walls
/// (tall, thin in one horizontal direction, long in the other) and small elements (under 2.5 m
/// in every direction: doors, columns, fittings).
struct RoomElements {
  struct Wall {
    std::uint32_t element = 0;
    Vec3f thicknessAxis = Vec3f::UnitX();  ///< Horizontal, across the wall.
  };
  std::vector<Wall> walls;
  std::vector<std::uint32_t> small;
};
RoomElements roomElements(const Model& model, const PackWorkspace& workspace);

/// One wall of the room built 1.5 to 10 cm off along its thickness (either way), half the time
/// one small element missing, and one or two pieces of clutter (a box, a pallet or a person),
/// drawn with `seed`. Nothing moves or goes missing in a room without walls or small elements.
DeviationSpec drawAsBuilt(const Model& model, const PackWorkspace& workspace, std::uint64_t seed);

}  // namespace plumb
