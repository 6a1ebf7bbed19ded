#include "desktop/synth/SynthFitOut.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace plumb {
namespace synth {
namespace {

constexpr int kWallGapMm = 20;    ///< Furniture to wall faces.
constexpr int kClearanceMm = 50;  ///< Furniture to other obstacles.
constexpr int kPlaceAttempts = 40;

/// A plan area that pieces taller than `maxHeightMm` must keep out of.
struct Obstacle {
  MmRect rect;
  int maxHeightMm = 0;
};

/// A table or bench top that clutter can stand on.
struct Surface {
  MmRect rect;
  int topMm = 0;
  std::vector<MmRect> items;
};

struct Piece {
  const char* family;
  const char* ifcType;
  char tag;
  int lengthMinMm, lengthMaxMm;  ///< Along the wall it stands against.
  int depthMinMm, depthMaxMm;
  int heightMinMm, heightMaxMm;
  bool againstWall;
  bool surface;  ///< Clutter may stand on it.
};

constexpr char kFurnishing[] = "IfcFurnishingElement";
constexpr char kProxy[] = "IfcBuildingElementProxy";

const Piece kTable{"Table", kFurnishing, 'F', 1200, 1800, 700, 900, 740, 760, false, true};
const Piece kCabinet{"Cabinet", kFurnishing, 'F', 800, 1200, 500, 600, 900, 2000, true, false};
const Piece kBed{"Bed", kFurnishing, 'F', 900, 1600, 2000, 2100, 450, 550, true, false};
const Piece kSofa{"Sofa", kFurnishing, 'F', 1800, 2400, 850, 950, 800, 850, true, false};
const Piece kShelf{"Shelf", kFurnishing, 'F', 800, 1600, 300, 400, 1800, 2000, true, false};
const Piece kBench{"Bench", kFurnishing, 'F', 2400, 4000, 750, 900, 900, 900, true, true};
const Piece kIsland{"Bench", kFurnishing, 'F', 2400, 3600, 900, 1200, 900, 900, false, true};
const Piece kMachine{"Machine", kProxy, 'X', 1000, 2000, 1000, 2000, 1000, 2000, false, false};

/// Four pieces per use; a room takes the first 1-4 (apartment) or 2-4 (lab).
std::vector<const Piece*> piecesFor(const std::string& use) {
  if (use == "Kitchen") return {&kTable, &kCabinet, &kCabinet, &kShelf};
  if (use == "Living room") return {&kSofa, &kTable, &kShelf, &kCabinet};
  if (use == "Bedroom") return {&kBed, &kCabinet, &kShelf, &kTable};
  if (use == "Bathroom") return {&kCabinet, &kShelf, &kCabinet, &kShelf};
  if (use == "Storage") return {&kShelf, &kShelf, &kCabinet, &kShelf};
  if (use == "Laboratory") return {&kBench, &kIsland, &kMachine, &kCabinet};
  if (use == "Clean room") return {&kIsland, &kMachine, &kBench, &kShelf};
  if (use == "Workshop") return {&kMachine, &kBench, &kMachine, &kShelf};
  if (use == "Store") return {&kShelf, &kShelf, &kShelf, &kCabinet};
  return {&kTable, &kShelf, &kCabinet, &kTable};  // Office and anything else.
}

/// Area in a room next to a door: the swing of a leaf, or the way through.
MmRect doorZone(const PlanDoor& d, bool high, int depth) {
  const MmRect& o = d.opening;
  if (d.alongX)
    return high ? MmRect{o.x0 - 100, o.y1, o.x1 + 100, o.y1 + depth}
                : MmRect{o.x0 - 100, o.y0 - depth, o.x1 + 100, o.y0};
  return high ? MmRect{o.x1, o.y0 - 100, o.x1 + depth, o.y1 + 100}
              : MmRect{o.x0 - depth, o.y0 - 100, o.x0, o.y1 + 100};
}

MmBox doorLeaf(const PlanDoor& d) {
  const MmRect& o = d.opening;
  const int thickness = 40, gap = 10, length = d.widthMm - 2 * gap;
  const int z0 = gap, z1 = d.heightMm - gap;
  if (d.alongX) {
    const int x = d.hingeLow ? o.x0 : o.x1 - thickness;
    const int y = d.leafHigh ? o.y1 + gap : o.y0 - gap - length;
    return {x, y, z0, x + thickness, y + length, z1};
  }
  const int y = d.hingeLow ? o.y0 : o.y1 - thickness;
  const int x = d.leafHigh ? o.x1 + gap : o.x0 - gap - length;
  return {x, y, z0, x + length, y + thickness, z1};
}

MmBox windowPane(const PlanWindow& w) {
  const MmRect& o = w.opening;
  if (w.alongX) {
    const int mid = (o.y0 + o.y1) / 2;
    return {o.x0, mid - 10, w.sillMm, o.x1, mid + 10, w.headMm};
  }
  const int mid = (o.x0 + o.x1) / 2;
  return {mid - 10, o.y0, w.sillMm, mid + 10, o.y1, w.headMm};
}

/// The area in front of a window inside its room.
MmRect windowZone(const PlanWindow& w, const MmRect& room) {
  const MmRect& o = w.opening;
  if (w.alongX)
    return o.y0 >= room.y1 ? MmRect{o.x0, room.y1 - 450, o.x1, room.y1}
                           : MmRect{o.x0, room.y0, o.x1, room.y0 + 450};
  return o.x0 >= room.x1 ? MmRect{room.x1 - 450, o.y0, room.x1, o.y1}
                         : MmRect{room.x0, o.y0, room.x0 + 450, o.y1};
}

bool isFree(const std::vector<Obstacle>& obstacles, const MmRect& r, int heightMm,
            int clearanceMm) {
  const MmRect e = r.expanded(clearanceMm);
  for (const Obstacle& o : obstacles)
    if (heightMm > o.maxHeightMm && e.overlaps(o.rect)) return false;
  return true;
}

std::string sizeName(int a, int b) {
  return std::to_string(a) + "x" + std::to_string(b);
}

class FitOut {
 public:
  FitOut(bool hiddenElements, SynthRandom& rng, Plan& plan)
      : hidden_(hiddenElements),
        rng_(rng),
        plan_(plan),
        p_(plan.params),
        obstacles_(plan.rooms.size()) {}

  void run() {
    openingsAndZones();
    for (std::size_t r = 0; r < plan_.rooms.size(); ++r) columns(int(r));
    for (std::size_t r = 0; r < plan_.rooms.size(); ++r)
      if (!plan_.rooms[r].corridor) furnish(int(r));
    if (p_.lab)
      for (std::size_t r = 0; r < plan_.rooms.size(); ++r)
        if (plan_.rooms[r].corridor) corridorDuct(int(r), false);
    if (!hidden_) return;
    for (std::size_t r = 0; r < plan_.rooms.size(); ++r)
      if (!plan_.rooms[r].corridor) concealedPipes(int(r));
    for (std::size_t r = 0; r < plan_.rooms.size(); ++r)
      if (plan_.rooms[r].corridor) corridorDuct(int(r), true);
  }

 private:
  void add(const char* ifcType, std::string family, char tag, const MmBox& box) {
    plan_.fitOut.push_back({ifcType, std::move(family), tag, {box}});
  }

  void addObstacle(int room, const MmRect& rect, int maxHeightMm) {
    const MmRect clipped = rect.clipped(plan_.rooms[room].interior);
    if (!clipped.empty()) obstacles_[room].push_back({clipped, maxHeightMm});
  }

  void openingsAndZones() {
    for (const PlanWindow& w : plan_.windows) {
      add("IfcWindow",
          "Window:Fixed " +
              sizeName(w.alongX ? w.opening.width() : w.opening.depth(), w.headMm - w.sillMm),
          'N', windowPane(w));
      addObstacle(w.room, windowZone(w, plan_.rooms[w.room].interior), w.sillMm - 50);
    }
    for (const PlanDoor& d : plan_.doors) {
      if (d.leaf)
        add("IfcDoor", "Door:Single " + sizeName(d.widthMm, d.heightMm), 'D', doorLeaf(d));
      const int depth = d.widthMm + 150;
      if (d.lowRoom >= 0) addObstacle(d.lowRoom, doorZone(d, false, depth), 0);
      if (d.highRoom >= 0) addObstacle(d.highRoom, doorZone(d, true, depth), 0);
    }
  }

  bool tryColumn(int room, const MmRect& rect) {
    if (!plan_.rooms[room].interior.contains(rect)) return false;
    if (!isFree(obstacles_[room], rect, p_.wallHeightMm, 0)) return false;
    add("IfcColumn", "Column:" + sizeName(rect.width(), rect.depth()), 'C',
        MmBox::fromPlan(rect, 0, p_.wallHeightMm));
    obstacles_[room].push_back({rect, 0});
    return true;
  }

  void columns(int room) {
    const PlanRoom& pr = plan_.rooms[room];
    const MmRect& c = pr.interior;
    const int s = p_.columnMm, half = s / 2;
    if (pr.corridor) {
      // Against the corridor walls, alternating sides, skipping door zones.
      const bool alongX = c.width() >= c.depth();
      const int start = alongX ? c.x0 : c.y0, end = alongX ? c.x1 : c.y1;
      for (int k = 0;; ++k) {
        const int at =
            start + p_.columnSpacingMm / 2 + k * p_.columnSpacingMm + rng_.uniformMm(-300, 300);
        if (at + half > end - 600) break;
        for (int attempt = 0; attempt < 2; ++attempt) {
          const bool high = (k + attempt) % 2 == 0;
          const MmRect rect = alongX ? (high ? MmRect{at - half, c.y1 - s, at + half, c.y1}
                                             : MmRect{at - half, c.y0, at + half, c.y0 + s})
                                     : (high ? MmRect{c.x1 - s, at - half, c.x1, at + half}
                                             : MmRect{c.x0, at - half, c.x0 + s, at + half});
          if (tryColumn(room, rect)) break;
        }
      }
      return;
    }
    if (p_.lab) {
      // A grid of free-standing columns in big rooms.
      const int g = 400;
      if (c.width() < 8000 || c.depth() < 8000) return;
      const int nx = std::max(2, int(std::lround(c.width() / 4500.0)));
      const int ny = std::max(2, int(std::lround(c.depth() / 4500.0)));
      for (int j = 1; j < ny; ++j) {
        for (int i = 1; i < nx; ++i) {
          const int cx = c.x0 + int(std::int64_t(c.width()) * i / nx);
          const int cy = c.y0 + int(std::int64_t(c.depth()) * j / ny);
          tryColumn(room, {cx - g / 2, cy - g / 2, cx + g / 2, cy + g / 2});
        }
      }
      return;
    }
    // Some wide apartment rooms: a column against the middle of the facade.
    const bool northSouth = pr.facade == int(PlanSide::North) || pr.facade == int(PlanSide::South);
    if (!northSouth || c.width() <= 5000 || !rng_.chance(0.4)) return;
    const int xm = (c.x0 + c.x1) / 2;
    tryColumn(room, pr.facade == int(PlanSide::North)
                        ? MmRect{xm - half, c.y1 - s, xm + half, c.y1}
                        : MmRect{xm - half, c.y0, xm + half, c.y0 + s});
  }

  bool placePiece(int room, const Piece& piece, MmRect& out, int& heightMm) {
    const MmRect& r = plan_.rooms[room].interior;
    const int gap = kWallGapMm;
    for (int attempt = 0; attempt < kPlaceAttempts; ++attempt) {
      const int length = rng_.uniformMm(piece.lengthMinMm, piece.lengthMaxMm);
      const int depth = rng_.uniformMm(piece.depthMinMm, piece.depthMaxMm);
      const int height = rng_.uniformMm(piece.heightMinMm, piece.heightMaxMm);
      MmRect rect;
      if (piece.againstWall) {
        const auto side = PlanSide(rng_.uniformInt(0, 3));
        const bool alongX = side == PlanSide::South || side == PlanSide::North;
        const int span = alongX ? r.width() : r.depth();
        const int across = alongX ? r.depth() : r.width();
        if (length + 2 * gap > span || depth + 2 * gap > across) continue;
        const int a =
            rng_.uniformMm((alongX ? r.x0 : r.y0) + gap, (alongX ? r.x1 : r.y1) - gap - length);
        switch (side) {
          case PlanSide::South:
            rect = {a, r.y0 + gap, a + length, r.y0 + gap + depth};
            break;
          case PlanSide::North:
            rect = {a, r.y1 - gap - depth, a + length, r.y1 - gap};
            break;
          case PlanSide::West:
            rect = {r.x0 + gap, a, r.x0 + gap + depth, a + length};
            break;
          case PlanSide::East:
            rect = {r.x1 - gap - depth, a, r.x1 - gap, a + length};
            break;
        }
      } else {
        const bool alongX = rng_.chance(0.5);
        const int sx = alongX ? length : depth, sy = alongX ? depth : length;
        if (sx + 2 * gap > r.width() || sy + 2 * gap > r.depth()) continue;
        // Free-standing pieces keep a walkway to the walls when the room allows it.
        const int mx = r.width() - sx >= 1200 ? 600 : gap;
        const int my = r.depth() - sy >= 1200 ? 600 : gap;
        const int x = rng_.uniformMm(r.x0 + mx, r.x1 - mx - sx);
        const int y = rng_.uniformMm(r.y0 + my, r.y1 - my - sy);
        rect = {x, y, x + sx, y + sy};
      }
      if (!r.expanded(-gap).contains(rect)) continue;
      if (!isFree(obstacles_[room], rect, height, kClearanceMm)) continue;
      out = rect;
      heightMm = height;
      return true;
    }
    return false;
  }

  void furnish(int room) {
    const PlanRoom& pr = plan_.rooms[room];
    const std::vector<const Piece*> pieces = piecesFor(pr.longName);
    const int count = p_.lab ? rng_.uniformInt(2, 4) : rng_.uniformInt(1, 4);
    std::vector<Surface> surfaces;
    for (int k = 0; k < count; ++k) {
      const Piece& piece = *pieces[std::size_t(k) % pieces.size()];
      MmRect rect;
      int height = 0;
      if (!placePiece(room, piece, rect, height)) continue;
      add(piece.ifcType, piece.family, piece.tag, MmBox::fromPlan(rect, 0, height));
      obstacles_[room].push_back({rect, 0});
      if (piece.surface) surfaces.push_back({rect, height, {}});
    }
    const int clutter = rng_.uniformInt(0, 3);
    for (int k = 0; k < clutter; ++k) {
      const int sx = rng_.uniformMm(200, 500), sy = rng_.uniformMm(200, 500);
      const int sz = rng_.uniformMm(200, 500);
      if (!surfaces.empty() && rng_.chance(0.5)) {
        Surface& s = surfaces[std::size_t(rng_.uniformInt(0, int(surfaces.size()) - 1))];
        if (s.rect.width() >= sx + 40 && s.rect.depth() >= sy + 40) {
          for (int attempt = 0; attempt < 10; ++attempt) {
            const int x = rng_.uniformMm(s.rect.x0 + 20, s.rect.x1 - 20 - sx);
            const int y = rng_.uniformMm(s.rect.y0 + 20, s.rect.y1 - 20 - sy);
            const MmRect rect{x, y, x + sx, y + sy};
            bool free = true;
            for (const MmRect& item : s.items) free = free && !item.expanded(20).overlaps(rect);
            if (!free) continue;
            s.items.push_back(rect);
            add(kProxy, "Box", 'X', MmBox::fromPlan(rect, s.topMm, s.topMm + sz));
            break;
          }
          continue;
        }
      }
      const MmRect& r = plan_.rooms[room].interior;
      for (int attempt = 0; attempt < 20; ++attempt) {
        const int x = rng_.uniformMm(r.x0 + kWallGapMm, r.x1 - kWallGapMm - sx);
        const int y = rng_.uniformMm(r.y0 + kWallGapMm, r.y1 - kWallGapMm - sy);
        const MmRect rect{x, y, x + sx, y + sy};
        if (!isFree(obstacles_[room], rect, sz, kClearanceMm)) continue;
        obstacles_[room].push_back({rect, 0});
        add(kProxy, "Box", 'X', MmBox::fromPlan(rect, 0, sz));
        break;
      }
    }
  }

  /// Pipes in the core of the room's facade wall: a riser near one end and a run along it.
  void concealedPipes(int room) {
    const PlanRoom& pr = plan_.rooms[room];
    if (pr.facade < 0) return;
    const auto side = PlanSide(pr.facade);
    const int te = p_.exteriorWallMm;
    const MmRect& r = pr.interior;
    if (!stripIsClear(plan_, sideStrip(r, side, te), room)) return;
    const bool riser = rng_.chance(0.25), run = rng_.chance(0.35);
    const bool alongX = side == PlanSide::South || side == PlanSide::North;
    const int start = alongX ? r.x0 : r.y0, end = alongX ? r.x1 : r.y1;
    const int mid = side == PlanSide::South   ? r.y0 - te / 2
                    : side == PlanSide::North ? r.y1 + te / 2
                    : side == PlanSide::West  ? r.x0 - te / 2
                                              : r.x1 + te / 2;
    auto box = [&](int a0, int a1, int z0, int z1) {
      return alongX ? MmBox{a0, mid - 25, z0, a1, mid + 25, z1}
                    : MmBox{mid - 25, a0, z0, mid + 25, a1, z1};
    };
    bool placedRiser = false;
    if (riser) {
      const MmBox b = box(start + 175, start + 225, 100, p_.wallHeightMm - 100);
      bool clear = true;
      for (const PlanWindow& w : plan_.windows)
        if (w.room == room && w.opening.overlaps(b.plan().expanded(100))) clear = false;
      if (clear) {
        add("IfcPipeSegment", "Pipe Segment:Concealed 50", 'P', b);
        placedRiser = true;
      }
    }
    if (run) {
      add("IfcPipeSegment", "Pipe Segment:Concealed 50", 'P',
          box(start + (placedRiser ? 300 : 100), end - 100, 300, 350));
    }
  }

  /// A duct along the corridor: hanging below the ceiling (lab) or inside the roof slab.
  void corridorDuct(int room, bool concealed) {
    const MmRect& c = plan_.rooms[room].interior;
    const bool alongX = c.width() >= c.depth();
    const int mid = alongX ? (c.y0 + c.y1) / 2 : (c.x0 + c.x1) / 2;
    const int h = p_.wallHeightMm;
    const int inset = concealed ? 100 : 300;
    const int half = concealed ? 50 : 200;
    const int z0 = concealed ? h + 75 : h - 600, z1 = concealed ? h + 175 : h - 300;
    const int a0 = (alongX ? c.x0 : c.y0) + inset, a1 = (alongX ? c.x1 : c.y1) - inset;
    if (a1 <= a0) return;
    const MmBox b = alongX ? MmBox{a0, mid - half, z0, a1, mid + half, z1}
                           : MmBox{mid - half, a0, z0, mid + half, a1, z1};
    add("IfcDuctSegment",
        concealed ? "Duct Segment:Concealed 100" : "Duct Segment:Rectangular 400x300", 'U', b);
  }

  bool hidden_;
  SynthRandom& rng_;
  Plan& plan_;
  const KindParams& p_;
  std::vector<std::vector<Obstacle>> obstacles_;
};

}  // namespace

void fitOutPlan(bool hiddenElements, SynthRandom& rng, Plan& plan) {
  FitOut(hiddenElements, rng, plan).run();
}

}  // namespace synth
}  // namespace plumb
