#pragma once
// Procedural building generator: the bundled sample and the benchmark building. It produces a
// Model, as an importer would, plus the ground-truth rooms. The output depends only on the
// options (std::mt19937_64 with our own range mappings, integer-millimetre layout), so a seed
// gives the same building, byte for byte, on every platform.
//
// Frame: BIM frame, metres, Z up, one storey "Level 0". Floor slab top at z = 0, roof slab bottom
// at the ceiling height (2.7 m apartment, 3.2 m lab); both 0.25 m thick.
//
// Layout: one or more "wings" side by side along y, each a corridor running along x with rooms on
// both sides; with two or more wings a spine corridor along y (at x = 0) joins them through a
// 1.2 m passage in each wing corridor's end wall. Courtyards separate the wings, so every room has
// a facade. A single room is generated alone. Every truth room, corridors included, has an
// IfcSpace with the same interior box.
//
// Element names follow IFC/Revit habits: "Basic Wall:Exterior 300:W0012", "Door:Single
// 900x2100:D0042", "Window:Fixed 1200x1200:N0007", "Column:300x300:C0003", "Table:F0101",
// "Box:X0020", "Machine:X0004", "Pipe Segment:Concealed 50:P0002", "Duct Segment:Concealed
// 100:U0001", "Floor:Concrete 250:S0001", "Roof:Concrete 250:S0002". Concealed elements (pipes in
// the core of exterior walls, ducts in the core of the roof slab) are never visible.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "desktop/model/Model.h"

namespace plumb {

enum class SynthKind { Apartment, Lab };

/// "apartment" or "lab".
const char* synthKindName(SynthKind kind);

struct SynthOptions {
  SynthKind kind = SynthKind::Apartment;
  /// Truth rooms including corridors, 1..2000; 0 = the default (94 apartment, 16 lab).
  int rooms = 0;
  std::uint64_t seed = 1;
  /// Adds pipes concealed in exterior walls and ducts concealed in the roof slab.
  bool hiddenElements = true;
};

constexpr int kSynthMaxRooms = 2000;

struct TruthRoom {
  std::string id;                          ///< "R001", ... in the order of SynthBuilding::rooms.
  std::string name;                        ///< IfcSpace Name and LongName: "A001 Kitchen".
  std::vector<Eigen::Vector2d> footprint;  ///< Interior (inside faces of walls), CCW, metres.
  double floorZ = 0;                       ///< Metres (floor slab top).
  double ceilingZ = 0;                     ///< Metres (roof slab bottom).
};

struct SynthBuilding {
  SynthOptions options;  ///< As requested, with `rooms` resolved to the actual count.
  /// format "synthetic", path "synthetic:<kind>:rooms=<n>:seed=<seed>", origin zero.
  Model model;
  std::vector<TruthRoom> rooms;  ///< model.spaces[i] is the IfcSpace of rooms[i].
};

/// Throws Error(InvalidArgument) when options.rooms is outside 0..kSynthMaxRooms or the kind is
/// unknown.
SynthBuilding synthesizeBuilding(const SynthOptions& options);

}  // namespace plumb
