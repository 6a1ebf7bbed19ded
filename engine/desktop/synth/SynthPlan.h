#pragma once
// Internal plan of the synthetic building generator (see BuildingSynth.h). Everything is in
// integer millimetres in the BIM frame (plan x/y, Z up, floor slab top at z = 0), so the layout,
// the wall rasterisation and the comparisons between coordinates are exact; conversion to metres
// happens once, when the Model is built.

#include <algorithm>
#include <string>
#include <vector>

namespace plumb {
namespace synth {

/// Axis-aligned plan rectangle [x0, x1] x [y0, y1], millimetres.
struct MmRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  int width() const { return x1 - x0; }
  int depth() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  /// True when the open interiors intersect (touching edges do not count).
  bool overlaps(const MmRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool contains(const MmRect& o) const {
    return o.x0 >= x0 && o.x1 <= x1 && o.y0 >= y0 && o.y1 <= y1;
  }
  MmRect expanded(int d) const { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
  MmRect clipped(const MmRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
};

/// Axis-aligned box, millimetres.
struct MmBox {
  int x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;

  static MmBox fromPlan(const MmRect& r, int z0, int z1) {
    return {r.x0, r.y0, z0, r.x1, r.y1, z1};
  }
  MmRect plan() const { return {x0, y0, x1, y1}; }
};

/// Sides of an axis-aligned room: -y, +y, -x, +x.
enum class PlanSide { South, North, West, East };

/// Dimensions of one building kind. Lengths in millimetres.
struct KindParams {
  char namePrefix = 'A';    ///< Space names: "A001", ...
  int wallHeightMm = 2700;  ///< Floor slab top to roof slab bottom.
  int slabThicknessMm = 250;
  int exteriorWallMm = 300;
  int interiorWallMm = 120;
  int corridorWidthMinMm = 1800, corridorWidthMaxMm = 2200;
  int roomWidthMinMm = 3000, roomWidthMaxMm = 5500;  ///< Along the corridor.
  int roomDepthMinMm = 4000, roomDepthMaxMm = 6000;  ///< Away from the corridor.
  int courtyardMinMm = 6000, courtyardMaxMm = 9000;  ///< Between two wings.
  int minCorridorLengthMm = 3000;
  int doorWidthMm = 900, doorHeightMm = 2100;
  int passageWidthMm = 1200;  ///< Door between a wing corridor and the spine.
  int windowSillMm = 900, windowHeightMm = 1200;
  int windowWidthMinMm = 1000, windowWidthMaxMm = 1600;
  int windowSpacingMm = 4500;       ///< A facade gets one window per this much width (min 1).
  int roomsForSpine = 14;           ///< From this many rooms on, several wings and a spine.
  double roomsPerWingSquare = 6.0;  ///< wings = round(sqrt(rooms / this)).
  double neighbourDoorShare = 0.2;  ///< Rooms that also get a door to a neighbour room.
  double doorLeafChance = 0.7;
  int columnMm = 300;          ///< Corridor and wall columns.
  int columnSpacingMm = 6000;  ///< Along corridors.
  bool lab = false;            ///< Lab fit-out (benches, machines, column grid, ducts).
};

struct PlanRoom {
  MmRect interior;  ///< Inside faces of the walls.
  bool corridor = false;
  std::string name;      ///< "A001".
  std::string longName;  ///< "Kitchen".
  int facade = -1;       ///< PlanSide of the main exterior wall (windows, pipes); -1 for none.
  std::vector<PlanSide> endSides;  ///< Further sides that may get a window when exterior.
};

/// A door opening through the wall gap between two rooms.
struct PlanDoor {
  MmRect opening;      ///< Plan of the hole: exactly the wall between the two interiors.
  bool alongX = true;  ///< The wall runs along x (the opening is thin in y).
  int lowRoom = -1;    ///< Room on the low side of the thin axis (-y or -x).
  int highRoom = -1;   ///< Room on the high side.
  int widthMm = 900;
  int heightMm = 2100;
  bool leaf = false;      ///< Has a door leaf standing open at 90 degrees.
  bool leafHigh = false;  ///< The leaf stands in the high-side room.
  bool hingeLow = false;  ///< Hinged at the low end of the opening along the wall.
};

/// A window opening through an exterior wall, filled with a glass pane.
struct PlanWindow {
  int room = -1;
  MmRect opening;  ///< Plan of the hole: the full wall thickness.
  bool alongX = true;
  int sillMm = 900, headMm = 2100;
};

/// A non-wall element: window pane, door leaf, column, furniture, clutter, pipe or duct.
struct PlanElement {
  std::string ifcType;  ///< "IfcFurnishingElement".
  std::string family;   ///< Name without the tag: "Table", "Column:300x300".
  char tag = 'X';       ///< Letter of the element tag in the name ("F" -> "Table:F0012").
  std::vector<MmBox> boxes;
};

struct Plan {
  KindParams params;
  std::vector<PlanRoom> rooms;
  std::vector<PlanDoor> doors;
  std::vector<PlanWindow> windows;
  std::vector<int> tileCutsY;  ///< Ascending y values crossing no wall (courtyard middles).
  std::vector<PlanElement> fitOut;
};

/// The band of thickness `t` just outside side `side` of `r`, over the full side.
inline MmRect sideStrip(const MmRect& r, PlanSide side, int t) {
  switch (side) {
    case PlanSide::South:
      return {r.x0, r.y0 - t, r.x1, r.y0};
    case PlanSide::North:
      return {r.x0, r.y1, r.x1, r.y1 + t};
    case PlanSide::West:
      return {r.x0 - t, r.y0, r.x0, r.y1};
    case PlanSide::East:
      return {r.x1, r.y0, r.x1 + t, r.y1};
  }
  return r;
}

/// True when no room interior other than `self` overlaps `strip`: within the exterior-wall
/// thickness of room `self`, such a strip is all wall (see PlanRaster.h).
inline bool stripIsClear(const Plan& plan, const MmRect& strip, int self) {
  for (std::size_t r = 0; r < plan.rooms.size(); ++r)
    if (int(r) != self && plan.rooms[r].interior.overlaps(strip)) return false;
  return true;
}

}  // namespace synth
}  // namespace plumb
