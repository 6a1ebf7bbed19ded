#pragma once
// Sites that differ from their model, drawn at random for the registration benchmark: a wall
// built off its design position, an element missing, and clutter standing in the room. Found
// from the geometry and the pack's shells alone, so that it works for any format (IFC types
// are not needed).

#include <cstdint>

#include "desktop/model/Model.h"
#include "desktop/sim/AsBuiltScene.h"
#include "headset/pack/Pack.h"

namespace plumb {

/// The elements of `model` that workspace `workspace` of `pack` sees: those that hold at least
/// kMinSeenPoints of its base-level shell points (the surfaces its probes see), as walls (tall,
/// thin in one horizontal direction, long in the other) and small elements (under 2.5 m in
/// every direction: doors, columns, fittings). An element near the room that it does not see
/// (the far side of a wall, the next room's walls) would change nothing a sweep there reads.
struct RoomElements {
  static constexpr std::size_t kMinSeenPoints = 20;
  struct Wall {
    std::uint32_t element = 0;
    Vec3f thicknessAxis = Vec3f::UnitX();  ///< Horizontal, across the wall.
  };
  std::vector<Wall> walls;
  std::vector<std::uint32_t> small;
};
RoomElements roomElements(const Model& model, const Pack& pack, std::size_t workspace);

/// One wall the room sees built 1.5 to 10 cm off along its thickness (either way), half the
/// time one small element it sees missing, and one or two pieces of clutter (a box, a pallet or
/// a person), drawn with `seed`. Nothing moves or goes missing in a room that sees no wall or
/// small element.
DeviationSpec drawAsBuilt(const Model& model, const Pack& pack, std::size_t workspace,
                          std::uint64_t seed);

}  // namespace plumb
