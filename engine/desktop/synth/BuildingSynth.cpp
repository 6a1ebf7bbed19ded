#include "desktop/synth/BuildingSynth.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_set>
#include <utility>

#include "desktop/synth/PlanRaster.h"
#include "desktop/synth/SynthFitOut.h"
#include "desktop/synth/SynthPlan.h"
#include "desktop/synth/SynthRandom.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using synth::KindParams;
using synth::MmBox;
using synth::MmRect;
using synth::Plan;
using synth::PlanDoor;
using synth::PlanRoom;
using synth::PlanSide;
using synth::PlanWindow;
using synth::SynthRandom;

constexpr char kStorey[] = "Level 0";

/// Millimetres to metres, correctly rounded (4120 -> the double nearest to 4.12).
double metres(int mm) {
  return mm / 1000.0;
}

KindParams paramsFor(SynthKind kind) {
  KindParams p;  // The defaults are the apartment's.
  if (kind == SynthKind::Lab) {
    p.namePrefix = 'L';
    p.wallHeightMm = 3200;
    p.corridorWidthMinMm = 2000, p.corridorWidthMaxMm = 2400;
    p.roomWidthMinMm = 6000, p.roomWidthMaxMm = 12000;
    p.roomDepthMinMm = 6000, p.roomDepthMaxMm = 12000;
    p.courtyardMinMm = 8000, p.courtyardMaxMm = 12000;
    p.doorWidthMm = 1200;
    p.windowSpacingMm = 3000;
    p.roomsForSpine = 10;
    p.roomsPerWingSquare = 5.0;
    p.lab = true;
  }
  return p;
}

std::string numbered(char prefix, int number) {
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%c%03d", prefix, number);
  return buffer;
}

/// Picks an index with probability proportional to its weight.
std::size_t pickWeighted(SynthRandom& rng, const std::vector<double>& weights) {
  double total = 0;
  for (double w : weights) total += w;
  double u = rng.uniform() * total;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (u < weights[i]) return i;
    u -= weights[i];
  }
  return weights.size() - 1;
}

std::string roomUse(const KindParams& p, const MmRect& r, SynthRandom& rng) {
  if (p.lab) {
    static const std::vector<std::string> uses = {"Laboratory", "Clean room", "Workshop", "Store",
                                                  "Office"};
    return uses[pickWeighted(rng, {5, 1.5, 1.5, 1, 1})];
  }
  static const std::vector<std::string> uses = {"Kitchen",  "Living room", "Bedroom",
                                                "Bathroom", "Office",      "Storage"};
  const bool small = double(r.width()) * r.depth() < 15e6;
  return uses[pickWeighted(rng, small ? std::vector<double>{0.5, 0, 1, 3, 1, 2}
                                      : std::vector<double>{2, 2, 3, 1.5, 1.5, 1})];
}

class Layout {
 public:
  Layout(const KindParams& p, SynthRandom& rng, Plan& plan) : p_(p), rng_(rng), plan_(plan) {}

  void build(int roomCount) {
    if (roomCount == 1) {
      singleRoom();
    } else {
      wings(roomCount);
    }
    windows();
    for (std::size_t r = 0; r < plan_.rooms.size(); ++r) {
      PlanRoom& room = plan_.rooms[r];
      room.name = numbered(p_.namePrefix, int(r) + 1);
      room.longName = room.corridor ? "Corridor" : roomUse(p_, room.interior, rng_);
    }
  }

 private:
  int addRoom(const MmRect& interior, bool corridor, int facade = -1) {
    PlanRoom room;
    room.interior = interior;
    room.corridor = corridor;
    room.facade = facade;
    plan_.rooms.push_back(std::move(room));
    return int(plan_.rooms.size()) - 1;
  }

  PlanDoor door(const MmRect& opening, bool alongX, int low, int high, int width, bool leaf) {
    PlanDoor d;
    d.opening = opening;
    d.alongX = alongX;
    d.lowRoom = low;
    d.highRoom = high;
    d.widthMm = width;
    d.heightMm = p_.doorHeightMm;
    d.leaf = leaf && rng_.chance(p_.doorLeafChance);
    d.hingeLow = rng_.chance(0.5);
    return d;
  }

  void singleRoom() {
    const int w = rng_.uniformMm(p_.roomWidthMinMm, p_.roomWidthMaxMm);
    const int d = rng_.uniformMm(p_.roomDepthMinMm, p_.roomDepthMaxMm);
    const int r = addRoom({0, 0, w, d}, false, int(PlanSide::South));
    plan_.rooms[r].endSides = {PlanSide::West, PlanSide::East, PlanSide::North};
  }

  /// Wings, each a corridor with a row of rooms on each side; a spine joins several wings.
  void wings(int roomCount) {
    const int ti = p_.interiorWallMm, te = p_.exteriorWallMm;
    int wingCount = 1;
    if (roomCount >= p_.roomsForSpine)
      wingCount = std::max(2, int(std::lround(std::sqrt(roomCount / p_.roomsPerWingSquare))));
    const bool spine = wingCount > 1;
    const int rooms = roomCount - (spine ? wingCount + 1 : 1);
    const int rows = 2 * wingCount;

    int spineIndex = -1, spineWidth = 0;
    if (spine) {
      spineWidth = rng_.uniformMm(p_.corridorWidthMinMm, p_.corridorWidthMaxMm);
      spineIndex = addRoom({}, true);
    }
    const int x0 = spine ? spineWidth + ti : 0;
    int yBase = 0;
    for (int w = 0; w < wingCount; ++w) {
      std::vector<int> widths[2], depths[2];
      int ends[2], maxDepth[2] = {0, 0};
      for (int s = 0; s < 2; ++s) {
        const int row = 2 * w + s;
        const int count = rooms / rows + (row < rooms % rows ? 1 : 0);
        for (int k = 0; k < count; ++k) {
          widths[s].push_back(rng_.uniformMm(p_.roomWidthMinMm, p_.roomWidthMaxMm));
          depths[s].push_back(rng_.uniformMm(p_.roomDepthMinMm, p_.roomDepthMaxMm));
          maxDepth[s] = std::max(maxDepth[s], depths[s].back());
        }
      }
      const int corridorWidth = rng_.uniformMm(p_.corridorWidthMinMm, p_.corridorWidthMaxMm);
      for (int s = 0; s < 2; ++s) {
        ends[s] = x0;
        for (int width : widths[s]) ends[s] += width + ti;
        if (!widths[s].empty()) ends[s] -= ti;
      }
      const int corridorEnd = std::max({ends[0], ends[1], x0 + p_.minCorridorLengthMm});
      // Stretch the last room of the shorter row to the corridor end when it stays in range.
      for (int s = 0; s < 2; ++s) {
        if (widths[s].empty()) continue;
        const int missing = corridorEnd - ends[s];
        if (widths[s].back() + missing <= p_.roomWidthMaxMm) widths[s].back() += missing;
      }
      const int yc0 = yBase + (widths[0].empty() ? 0 : maxDepth[0] + ti);
      const int yc1 = yc0 + corridorWidth;
      const int corridor = addRoom({x0, yc0, corridorEnd, yc1}, true);
      if (spine) {
        const int mid = (yc0 + yc1) / 2, half = p_.passageWidthMm / 2;
        plan_.doors.push_back(door({spineWidth, mid - half, x0, mid + half}, false, spineIndex,
                                   corridor, p_.passageWidthMm, false));
      }
      int top = yc1;
      for (int s = 0; s < 2; ++s) {
        const bool south = s == 0;
        const int face = south ? yc0 - ti : yc1 + ti;  // Room side of the corridor wall.
        std::vector<int> row;
        int x = x0;
        for (std::size_t k = 0; k < widths[s].size(); ++k) {
          const int width = widths[s][k], depth = depths[s][k];
          const MmRect r = south ? MmRect{x, face - depth, x + width, face}
                                 : MmRect{x, face, x + width, face + depth};
          const int room = addRoom(r, false, int(south ? PlanSide::South : PlanSide::North));
          if (k == 0) plan_.rooms[room].endSides.push_back(PlanSide::West);
          if (k + 1 == widths[s].size()) plan_.rooms[room].endSides.push_back(PlanSide::East);
          row.push_back(room);
          top = std::max(top, r.y1);
          const int dx = rng_.uniformMm(r.x0 + 150, r.x1 - 150 - p_.doorWidthMm);
          const MmRect opening = south ? MmRect{dx, face, dx + p_.doorWidthMm, yc0}
                                       : MmRect{dx, yc1, dx + p_.doorWidthMm, face};
          PlanDoor d = south ? door(opening, true, room, corridor, p_.doorWidthMm, true)
                             : door(opening, true, corridor, room, p_.doorWidthMm, true);
          d.leafHigh = !south;  // The leaf stands in the room.
          plan_.doors.push_back(d);
          x += width + ti;
        }
        neighbourCandidates(row, depths[s], face, south);
      }
      if (w + 1 < wingCount) {
        const int court = rng_.uniformMm(p_.courtyardMinMm, p_.courtyardMaxMm);
        plan_.tileCutsY.push_back(top + te + court / 2);
        yBase = top + 2 * te + court;
      }
    }
    neighbourDoors();
    if (spine) {
      MmRect extent = plan_.rooms[1].interior;
      for (std::size_t r = 1; r < plan_.rooms.size(); ++r) {
        extent.y0 = std::min(extent.y0, plan_.rooms[r].interior.y0);
        extent.y1 = std::max(extent.y1, plan_.rooms[r].interior.y1);
      }
      plan_.rooms[spineIndex].interior = {0, extent.y0, spineWidth, extent.y1};
    }
  }

  /// Records the partitions of a row that can take a door, away from the corridor door leaves.
  void neighbourCandidates(const std::vector<int>& row, const std::vector<int>& depths, int face,
                           bool south) {
    const int dw = p_.doorWidthMm;
    for (std::size_t k = 0; k + 1 < row.size(); ++k) {
      const int depth = std::min(depths[k], depths[k + 1]);
      const int nearMm = dw + 400, farMm = depth - 150 - dw;  // Offsets from the corridor wall.
      if (farMm >= nearMm) partitions_.push_back({row[k], row[k + 1], face, south, nearMm, farMm});
    }
  }

  /// Doors through a random choice of partitions, so that about `neighbourDoorShare` of the
  /// rooms get one.
  void neighbourDoors() {
    const int dw = p_.doorWidthMm;
    int rooms = 0;
    for (const PlanRoom& room : plan_.rooms) rooms += room.corridor ? 0 : 1;
    const std::size_t wanted =
        std::min(partitions_.size(), std::size_t(std::lround(0.5 * p_.neighbourDoorShare * rooms)));
    for (std::size_t k = 0; k < wanted; ++k) {  // Partial Fisher-Yates shuffle.
      std::swap(partitions_[k],
                partitions_[std::size_t(rng_.uniformInt(int(k), int(partitions_.size()) - 1))]);
      const Partition& c = partitions_[k];
      const MmRect& a = plan_.rooms[c.low].interior;
      const MmRect& b = plan_.rooms[c.high].interior;
      const int offset = rng_.uniformMm(c.nearMm, c.farMm);
      const int y0 = c.south ? c.face - offset - dw : c.face + offset;
      PlanDoor d = door({a.x1, y0, b.x0, y0 + dw}, false, c.low, c.high, dw, true);
      d.leafHigh = rng_.chance(0.5);
      plan_.doors.push_back(d);
    }
  }

  /// Windows in the exterior walls of rooms: along the facade, sometimes at the row ends.
  void windows() {
    for (std::size_t r = 0; r < plan_.rooms.size(); ++r) {
      const PlanRoom& room = plan_.rooms[r];
      if (room.corridor || room.facade < 0) continue;
      sideWindows(int(r), PlanSide(room.facade), false);
      for (PlanSide side : room.endSides) sideWindows(int(r), side, true);
    }
  }

  void sideWindows(int room, PlanSide side, bool optional) {
    if (optional && !rng_.chance(0.6)) return;
    const MmRect& r = plan_.rooms[room].interior;
    const int te = p_.exteriorWallMm;
    const bool alongX = side == PlanSide::South || side == PlanSide::North;
    const int start = alongX ? r.x0 : r.y0, length = alongX ? r.width() : r.depth();
    const int count = optional ? 1 : std::max(1, length / p_.windowSpacingMm);
    const MmRect strip = synth::sideStrip(r, side, te);
    for (int k = 0; k < count; ++k) {
      const int segment0 = start + length * k / count, segment1 = start + length * (k + 1) / count;
      const int width = std::min(rng_.uniformMm(p_.windowWidthMinMm, p_.windowWidthMaxMm),
                                 segment1 - segment0 - 600);
      if (width < p_.windowWidthMinMm) continue;
      const int slack = (segment1 - segment0 - width) / 2 - 300;
      const int a0 = (segment0 + segment1 - width) / 2 + rng_.uniformMm(-slack, slack);
      PlanWindow w;
      w.room = room;
      w.alongX = alongX;
      w.opening = alongX ? MmRect{a0, strip.y0, a0 + width, strip.y1}
                         : MmRect{strip.x0, a0, strip.x1, a0 + width};
      w.sillMm = p_.windowSillMm;
      w.headMm = p_.windowSillMm + p_.windowHeightMm;
      if (!synth::stripIsClear(plan_, w.opening.expanded(50), room)) continue;
      plan_.windows.push_back(w);
    }
  }

  /// A partition between two rooms of a row that can take a door at an offset from the
  /// corridor wall in [nearMm, farMm].
  struct Partition {
    int low, high, face;
    bool south;
    int nearMm, farMm;
  };

  const KindParams& p_;
  SynthRandom& rng_;
  Plan& plan_;
  std::vector<Partition> partitions_;
};

/// Emits elements and spaces into a ModelBuilder, in metres, with unique GlobalIds.
class Emitter {
 public:
  explicit Emitter(std::uint64_t seed) : ids_(seed ^ 0x9E3779B97F4A7C15ull) {}

  void element(const std::string& ifcType, const std::string& name,
               const std::vector<MmBox>& boxes) {
    const std::uint32_t index = builder_.addElement({globalId(), ifcType, name, kStorey});
    std::vector<Vec3d> vertices;
    std::vector<std::uint32_t> indices;
    for (const MmBox& b : boxes) appendBox(b, vertices, indices);
    builder_.addTriangles(index, vertices, indices);
  }

  void space(const PlanRoom& room, int heightMm) {
    ModelSpace space;
    space.globalId = globalId();
    space.name = room.name;
    space.longName = room.longName;
    space.storey = kStorey;
    const MmRect& r = room.interior;
    space.volumeM3 = double(r.width()) * r.depth() * heightMm * 1e-9;
    std::vector<Vec3d> vertices;
    std::vector<std::uint32_t> indices;
    appendBox(MmBox::fromPlan(r, 0, heightMm), vertices, indices);
    builder_.addSpace(std::move(space), vertices, indices);
  }

  Model build(std::string path) { return builder_.build(std::move(path), "synthetic"); }

 private:
  std::string globalId() {
    for (;;) {
      std::string id = ids_.ifcGlobalId();
      if (used_.insert(id).second) return id;
    }
  }

  /// A closed box of 12 triangles, counter-clockwise seen from outside.
  static void appendBox(const MmBox& b, std::vector<Vec3d>& vertices,
                        std::vector<std::uint32_t>& indices) {
    const auto base = std::uint32_t(vertices.size());
    for (int k = 0; k < 8; ++k)  // Vertex k has x from bit 0, y from bit 1, z from bit 2.
      vertices.emplace_back(metres(k & 1 ? b.x1 : b.x0), metres(k & 2 ? b.y1 : b.y0),
                            metres(k & 4 ? b.z1 : b.z0));
    static const std::uint32_t faces[36] = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                            2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    for (std::uint32_t f : faces) indices.push_back(base + f);
  }

  SynthRandom ids_;
  std::unordered_set<std::string> used_;
  ModelBuilder builder_;
};

std::string tagged(const std::string& family, char tag, int number) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%c%04d", tag, number);
  return family + ":" + buffer;
}

}  // namespace

const char* synthKindName(SynthKind kind) {
  return kind == SynthKind::Lab ? "lab" : "apartment";
}

SynthBuilding synthesizeBuilding(const SynthOptions& options) {
  if (options.kind != SynthKind::Apartment && options.kind != SynthKind::Lab)
    throw Error(ErrorCode::InvalidArgument, "", "unknown synthetic building kind");
  if (options.rooms < 0 || options.rooms > kSynthMaxRooms)
    throw Error(ErrorCode::InvalidArgument, "",
                "synthetic building rooms must be 1.." + std::to_string(kSynthMaxRooms) +
                    " (0 for the default), got " + std::to_string(options.rooms));
  SynthBuilding building;
  building.options = options;
  if (building.options.rooms == 0)
    building.options.rooms = options.kind == SynthKind::Lab ? 16 : 94;

  Plan plan;
  plan.params = paramsFor(options.kind);
  const KindParams& p = plan.params;
  SynthRandom rng(options.seed);
  Layout(p, rng, plan).build(building.options.rooms);
  synth::fitOutPlan(options.hiddenElements, rng, plan);

  synth::RasterInput raster;
  for (const PlanRoom& room : plan.rooms) raster.rooms.push_back(room.interior);
  for (const PlanDoor& d : plan.doors) raster.openings.push_back({d.opening, 0, d.heightMm});
  for (const PlanWindow& w : plan.windows)
    raster.openings.push_back({w.opening, w.sillMm, w.headMm});
  raster.tileCutsY = plan.tileCutsY;
  raster.exteriorWallMm = p.exteriorWallMm;
  raster.wallHeightMm = p.wallHeightMm;
  const synth::RasterResult walls = synth::rasterizePlan(raster);

  Emitter emit(options.seed);
  std::vector<MmBox> floor, roof;
  for (const MmRect& r : walls.footprint) {
    floor.push_back(MmBox::fromPlan(r, -p.slabThicknessMm, 0));
    roof.push_back(MmBox::fromPlan(r, p.wallHeightMm, p.wallHeightMm + p.slabThicknessMm));
  }
  const std::string slab = "Concrete " + std::to_string(p.slabThicknessMm);
  emit.element("IfcSlab", tagged("Floor:" + slab, 'S', 1), floor);
  emit.element("IfcSlab", tagged("Roof:" + slab, 'S', 2), roof);
  int wallNumber = 0;
  for (const synth::RasterWall& wall : walls.walls) {
    const std::string family = wall.exterior
                                   ? "Basic Wall:Exterior " + std::to_string(p.exteriorWallMm)
                                   : "Basic Wall:Interior " + std::to_string(p.interiorWallMm);
    emit.element("IfcWall", tagged(family, 'W', ++wallNumber), wall.boxes);
  }
  std::map<char, int> numbers;
  for (const synth::PlanElement& e : plan.fitOut)
    emit.element(e.ifcType, tagged(e.family, e.tag, ++numbers[e.tag]), e.boxes);

  const double ceiling = metres(p.wallHeightMm);
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const PlanRoom& room = plan.rooms[r];
    emit.space(room, p.wallHeightMm);
    TruthRoom truth;
    truth.id = numbered('R', int(r) + 1);
    truth.name = room.name + " " + room.longName;
    const MmRect& i = room.interior;
    truth.footprint = {{metres(i.x0), metres(i.y0)},
                       {metres(i.x1), metres(i.y0)},
                       {metres(i.x1), metres(i.y1)},
                       {metres(i.x0), metres(i.y1)}};
    truth.floorZ = 0;
    truth.ceilingZ = ceiling;
    building.rooms.push_back(std::move(truth));
  }
  building.model = emit.build(std::string("synthetic:") + synthKindName(options.kind) +
                              ":rooms=" + std::to_string(building.options.rooms) +
                              ":seed=" + std::to_string(options.seed));
  return building;
}

}  // namespace plumb
