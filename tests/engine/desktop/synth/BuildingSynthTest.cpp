#include "desktop/synth/BuildingSynth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <queue>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "desktop/synth/GlbWriter.h"
#include "headset/common/Error.h"

#include "TestSupport.h"

namespace plumb {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

constexpr double kEps = 1e-5;

struct Box {
  Vector3d lo, hi;
  std::uint32_t element;
  bool contains(const Vector3d& p, double tol = kEps) const {
    return (p.array() >= lo.array() - tol).all() && (p.array() <= hi.array() + tol).all();
  }
};

struct Rect {
  double x0, y0, x1, y1;
};

SynthBuilding make(SynthKind kind, int rooms, std::uint64_t seed = 1, bool hidden = true) {
  SynthOptions options;
  options.kind = kind;
  options.rooms = rooms;
  options.seed = seed;
  options.hiddenElements = hidden;
  return synthesizeBuilding(options);
}

const SynthBuilding& defaultApartment() {
  static const SynthBuilding building = make(SynthKind::Apartment, 0);
  return building;
}

/// The buildings the geometric checks run on.
std::vector<const SynthBuilding*> variants() {
  static const std::vector<SynthBuilding> extra = [] {
    std::vector<SynthBuilding> v;
    for (int rooms : {1, 2, 5, 16}) v.push_back(make(SynthKind::Apartment, rooms, 7));
    v.push_back(make(SynthKind::Apartment, 94, 3));
    for (int rooms : {1, 16}) v.push_back(make(SynthKind::Lab, rooms, 2));
    return v;
  }();
  std::vector<const SynthBuilding*> out = {&defaultApartment()};
  for (const SynthBuilding& b : extra) out.push_back(&b);
  return out;
}

std::string label(const SynthBuilding& b) {
  return std::string(synthKindName(b.options.kind)) + " rooms=" + std::to_string(b.options.rooms) +
         " seed=" + std::to_string(b.options.seed);
}

Vector3d vertex(const Model& m, std::uint32_t v) {
  return m.origin + m.mesh.vertices[v].cast<double>();
}

/// Every run of 12 consecutive triangles of one element, as its bounding box.
std::vector<Box> boxesOf(const Model& m) {
  std::vector<Box> boxes;
  for (std::size_t t = 0; t + 12 <= m.mesh.triangles.size(); t += 12) {
    Box b{Vector3d::Constant(1e30), Vector3d::Constant(-1e30), m.triangleElement[t]};
    for (std::size_t k = t; k < t + 12; ++k)
      for (std::uint32_t v : m.mesh.triangles[k]) {
        b.lo = b.lo.cwiseMin(vertex(m, v));
        b.hi = b.hi.cwiseMax(vertex(m, v));
      }
    boxes.push_back(b);
  }
  return boxes;
}

/// Boxes in a 2-D bucket grid for point queries.
class BoxIndex {
 public:
  BoxIndex(const std::vector<Box>& boxes, const std::function<bool(const Box&)>& keep)
      : boxes_(boxes) {
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if (!keep(boxes[i])) continue;
      for (int x = cell(boxes[i].lo.x()); x <= cell(boxes[i].hi.x()); ++x)
        for (int y = cell(boxes[i].lo.y()); y <= cell(boxes[i].hi.y()); ++y)
          buckets_[{x, y}].push_back(i);
    }
  }
  const Box* find(const Vector3d& p) const {
    const auto it = buckets_.find({cell(p.x()), cell(p.y())});
    if (it == buckets_.end()) return nullptr;
    for (std::size_t i : it->second)
      if (boxes_[i].contains(p)) return &boxes_[i];
    return nullptr;
  }

 private:
  static int cell(double v) { return int(std::floor(v / 2.0)); }
  const std::vector<Box>& boxes_;
  std::map<std::pair<int, int>, std::vector<std::size_t>> buckets_;
};

std::function<bool(const Box&)> ofType(const Model& m, std::set<std::string> types) {
  return [&m, types](const Box& b) { return types.count(m.elements[b.element].type) > 0; };
}

Rect rectOf(const TruthRoom& room) {
  Rect r{1e30, 1e30, -1e30, -1e30};
  for (const Eigen::Vector2d& p : room.footprint) {
    r.x0 = std::min(r.x0, p.x()), r.y0 = std::min(r.y0, p.y());
    r.x1 = std::max(r.x1, p.x()), r.y1 = std::max(r.y1, p.y());
  }
  return r;
}

bool insideRect(const Rect& r, double x, double y, double tol = kEps) {
  return x > r.x0 - tol && x < r.x1 + tol && y > r.y0 - tol && y < r.y1 + tol;
}

int roomAt(const std::vector<Rect>& rooms, double x, double y) {
  for (std::size_t i = 0; i < rooms.size(); ++i)
    if (insideRect(rooms[i], x, y, -kEps)) return int(i);
  return -1;
}

bool isCorridor(const TruthRoom& room) {
  return room.name.size() >= 8 && room.name.compare(room.name.size() - 8, 8, "Corridor") == 0;
}

TEST(BuildingSynth, RoomCountMatchesTheOption) {
  for (int rooms : {1, 2, 3, 4, 5, 13, 14, 16, 94, 95, 300, 2000}) {
    const SynthBuilding b = make(SynthKind::Apartment, rooms, std::uint64_t(rooms));
    EXPECT_EQ(b.rooms.size(), std::size_t(rooms)) << "apartment " << rooms;
    EXPECT_EQ(b.model.spaces.size(), std::size_t(rooms)) << "apartment " << rooms;
  }
  for (int rooms : {1, 2, 9, 10, 16, 50}) {
    const SynthBuilding b = make(SynthKind::Lab, rooms, 5);
    EXPECT_EQ(b.rooms.size(), std::size_t(rooms)) << "lab " << rooms;
  }
  EXPECT_EQ(defaultApartment().rooms.size(), 94u);
  EXPECT_EQ(defaultApartment().options.rooms, 94);
  EXPECT_EQ(make(SynthKind::Lab, 0).rooms.size(), 16u);
}

TEST(BuildingSynth, RejectsBadOptions) {
  for (int rooms : {-1, kSynthMaxRooms + 1}) {
    try {
      make(SynthKind::Apartment, rooms);
      ADD_FAILURE() << "no error for rooms=" << rooms;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    }
  }
}

using test::readFile;

using test::TempDir;

TEST(BuildingSynth, DeterministicPerSeed) {
  const TempDir dir;
  writeGlb(make(SynthKind::Apartment, 30, 11).model, (dir.path() / "a.glb").string());
  writeGlb(make(SynthKind::Apartment, 30, 11).model, (dir.path() / "b.glb").string());
  writeGlb(make(SynthKind::Apartment, 30, 12).model, (dir.path() / "c.glb").string());
  const std::string a = readFile(dir.path() / "a.glb");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, readFile(dir.path() / "b.glb"));
  EXPECT_NE(a, readFile(dir.path() / "c.glb"));
  EXPECT_FALSE(fs::exists(dir.path() / "a.glb.tmp"));
}

TEST(BuildingSynth, EveryBoxIsClosedAndOutward) {
  for (const SynthBuilding* b : variants()) {
    SCOPED_TRACE(label(*b));
    const Model& m = b->model;
    ASSERT_EQ(m.mesh.triangles.size(), m.triangleElement.size());
    ASSERT_EQ(m.mesh.triangles.size() % 12, 0u);
    std::vector<double> volume(m.elements.size(), 0.0);
    for (std::size_t t = 0; t < m.mesh.triangles.size(); t += 12) {
      // Each edge of the 12 triangles is used once in each direction (closed, consistent).
      std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
      Vector3d lo = Vector3d::Constant(1e30), hi = -lo;
      double signedVolume = 0;
      for (std::size_t k = t; k < t + 12; ++k) {
        ASSERT_EQ(m.triangleElement[k], m.triangleElement[t]);
        const Triangle& tri = m.mesh.triangles[k];
        for (int e = 0; e < 3; ++e) ++edges[{tri[e], tri[(e + 1) % 3]}];
        const Vector3d a = vertex(m, tri[0]), c1 = vertex(m, tri[1]), c2 = vertex(m, tri[2]);
        signedVolume += a.dot(c1.cross(c2)) / 6.0;
        for (const Vector3d& p : {a, c1, c2}) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      }
      for (const auto& [edge, count] : edges) {
        EXPECT_EQ(count, 1);
        EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
      }
      const double boxVolume = (hi - lo).prod();
      EXPECT_GT(boxVolume, 0);
      EXPECT_NEAR(signedVolume, boxVolume, 1e-4 * std::max(1.0, boxVolume));
      volume[m.triangleElement[t]] += signedVolume;
    }
    for (std::size_t e = 0; e < m.elements.size(); ++e)
      EXPECT_GT(volume[e], 0) << m.elements[e].name;
    for (const ModelSpace& s : m.spaces) {
      double v = 0;
      for (const Triangle& tri : s.mesh.triangles)
        v +=
            s.mesh.vertices[tri[0]].cast<double>().dot(s.mesh.vertices[tri[1]].cast<double>().cross(
                s.mesh.vertices[tri[2]].cast<double>())) /
            6.0;
      EXPECT_EQ(s.mesh.triangles.size(), 12u);
      EXPECT_NEAR(v, s.volumeM3, 1e-3 * s.volumeM3) << s.name;
    }
  }
}

TEST(BuildingSynth, RoomsAreInsideTheBuildingAndDisjoint) {
  for (const SynthBuilding* b : variants()) {
    SCOPED_TRACE(label(*b));
    const Model& m = b->model;
    const std::vector<Box> boxes = boxesOf(m);
    const BoxIndex floor(boxes, [&](const Box& x) {
      return m.elements[x.element].type == "IfcSlab" && std::abs(x.hi.z()) < kEps;
    });
    const BoxIndex walls(boxes, ofType(m, {"IfcWall"}));
    std::vector<Rect> rects;
    for (const TruthRoom& room : b->rooms) {
      ASSERT_EQ(room.footprint.size(), 4u);
      double area = 0;
      for (std::size_t i = 0; i < 4; ++i) {
        const Eigen::Vector2d& p = room.footprint[i];
        const Eigen::Vector2d& q = room.footprint[(i + 1) % 4];
        area += 0.5 * (p.x() * q.y() - q.x() * p.y());
      }
      EXPECT_GT(area, 0) << room.name << " is not counter-clockwise";
      EXPECT_EQ(room.floorZ, 0.0);
      EXPECT_NEAR(room.ceilingZ, b->options.kind == SynthKind::Lab ? 3.2 : 2.7, 1e-12);
      rects.push_back(rectOf(room));
    }
    for (std::size_t i = 0; i < rects.size(); ++i) {
      const Rect& r = rects[i];
      for (std::size_t j = i + 1; j < rects.size(); ++j) {
        const Rect& o = rects[j];
        EXPECT_FALSE(r.x0 < o.x1 - kEps && o.x0 < r.x1 - kEps && r.y0 < o.y1 - kEps &&
                     o.y0 < r.y1 - kEps)
            << b->rooms[i].name << " overlaps " << b->rooms[j].name;
      }
      // Floor under the whole room; no wall anywhere inside it.
      for (double x = r.x0; x <= r.x1 + 1e-9; x += std::max(0.05, (r.x1 - r.x0) / 40)) {
        for (double y = r.y0; y <= r.y1 + 1e-9; y += std::max(0.05, (r.y1 - r.y0) / 40)) {
          EXPECT_NE(floor.find({x, y, -0.01}), nullptr) << b->rooms[i].name;
          const double ix = std::clamp(x, r.x0 + 2e-3, r.x1 - 2e-3);
          const double iy = std::clamp(y, r.y0 + 2e-3, r.y1 - 2e-3);
          for (double z : {0.05, 1.0, 2.0, 2.65})
            ASSERT_EQ(walls.find({ix, iy, z}), nullptr) << b->rooms[i].name << " has a wall inside";
        }
      }
    }
  }
}

/// Walks outward from each room's boundary: it must meet a wall or window, or (through a door)
/// another room, never the outside. Above the door heads only walls may be met.
TEST(BuildingSynth, RoomsAreClosed) {
  for (const SynthBuilding* b : variants()) {
    SCOPED_TRACE(label(*b));
    const Model& m = b->model;
    const std::vector<Box> boxes = boxesOf(m);
    const BoxIndex walls(boxes, ofType(m, {"IfcWall"}));
    const BoxIndex blockers(boxes, ofType(m, {"IfcWall", "IfcWindow"}));
    std::vector<Rect> rects;
    for (const TruthRoom& room : b->rooms) rects.push_back(rectOf(room));
    for (std::size_t i = 0; i < rects.size(); ++i) {
      const Rect& r = rects[i];
      struct Side {
        double ax, ay, bx, by, nx, ny;
      };
      const Side sides[4] = {{r.x0, r.y0, r.x1, r.y0, 0, -1},
                             {r.x0, r.y1, r.x1, r.y1, 0, 1},
                             {r.x0, r.y0, r.x0, r.y1, -1, 0},
                             {r.x1, r.y0, r.x1, r.y1, 1, 0}};
      int leaks = 0;
      for (const Side& s : sides) {
        const double length = std::hypot(s.bx - s.ax, s.by - s.ay);
        for (double u = 0.01; u < length - 0.01; u += 0.05) {
          const double px = s.ax + (s.bx - s.ax) * u / length;
          const double py = s.ay + (s.by - s.ay) * u / length;
          if (!walls.find({px + 0.005 * s.nx, py + 0.005 * s.ny, 2.5})) ++leaks;
          for (double z : {0.3, 1.5}) {
            bool closed = false;
            for (double d = 0.005; d < 0.33 && !closed; d += 0.01) {
              const double qx = px + d * s.nx, qy = py + d * s.ny;
              closed = blockers.find({qx, qy, z}) != nullptr || roomAt(rects, qx, qy) >= 0;
            }
            if (!closed) ++leaks;
          }
        }
      }
      EXPECT_EQ(leaks, 0) << b->rooms[i].name;
    }
  }
}

/// Door graph from the geometry: two rooms facing each other across a wall gap are connected
/// when a free stretch of at least 0.8 m crosses the gap at z = 1 m and z = 2 m.
std::vector<std::set<int>> doorGraph(const SynthBuilding& b) {
  const Model& m = b.model;
  const std::vector<Box> boxes = boxesOf(m);
  const BoxIndex solid(boxes, [](const Box&) { return true; });
  std::vector<Rect> rects;
  for (const TruthRoom& room : b.rooms) rects.push_back(rectOf(room));
  std::vector<std::set<int>> graph(rects.size());
  for (std::size_t i = 0; i < rects.size(); ++i) {
    for (std::size_t j = 0; j < rects.size(); ++j) {
      const Rect &a = rects[i], &c = rects[j];
      // Only check j above or right of i, across a gap of at most 0.35 m.
      for (int axis = 0; axis < 2; ++axis) {
        const double gap = axis == 0 ? c.x0 - a.x1 : c.y0 - a.y1;
        if (gap <= 0 || gap > 0.35) continue;
        const double lo = axis == 0 ? std::max(a.y0, c.y0) : std::max(a.x0, c.x0);
        const double hi = axis == 0 ? std::min(a.y1, c.y1) : std::min(a.x1, c.x1);
        const double across = axis == 0 ? a.x1 + gap / 2 : a.y1 + gap / 2;
        double run = 0, best = 0;
        for (double u = lo + 0.01; u < hi; u += 0.02) {
          const double x = axis == 0 ? across : u, y = axis == 0 ? u : across;
          const bool free = !solid.find({x, y, 1.0}) && !solid.find({x, y, 2.0});
          run = free ? run + 0.02 : 0;
          best = std::max(best, run);
        }
        if (best >= 0.8) {
          graph[i].insert(int(j));
          graph[j].insert(int(i));
        }
      }
    }
  }
  return graph;
}

TEST(BuildingSynth, EveryRoomIsReachableThroughDoors) {
  for (const SynthBuilding* b : variants()) {
    SCOPED_TRACE(label(*b));
    const std::vector<std::set<int>> graph = doorGraph(*b);
    std::vector<char> seen(graph.size(), 0);
    std::queue<int> queue;
    queue.push(0);
    seen[0] = 1;
    while (!queue.empty()) {
      const int r = queue.front();
      queue.pop();
      for (int n : graph[r])
        if (!seen[n]) seen[n] = 1, queue.push(n);
    }
    for (std::size_t r = 0; r < graph.size(); ++r) {
      EXPECT_TRUE(seen[r]) << b->rooms[r].name << " is unreachable";
      if (graph.size() == 1 || isCorridor(b->rooms[r])) continue;
      bool toCorridor = false;
      for (int n : graph[r]) toCorridor = toCorridor || isCorridor(b->rooms[std::size_t(n)]);
      EXPECT_TRUE(toCorridor) << b->rooms[r].name << " has no door to a corridor";
    }
  }
}

TEST(BuildingSynth, EveryRoomHasAMatchingSpace) {
  for (const SynthBuilding* b : variants()) {
    SCOPED_TRACE(label(*b));
    ASSERT_EQ(b->model.spaces.size(), b->rooms.size());
    for (std::size_t i = 0; i < b->rooms.size(); ++i) {
      const TruthRoom& room = b->rooms[i];
      const ModelSpace& space = b->model.spaces[i];
      EXPECT_EQ(space.name + " " + space.longName, room.name);
      EXPECT_EQ(space.storey, "Level 0");
      char id[32];
      std::snprintf(id, sizeof id, "R%03zu", i + 1);
      EXPECT_EQ(room.id, id);
      const Rect r = rectOf(room);
      Vec3f lo, hi;
      meshBounds(space.mesh, lo, hi);
      const Vector3d l = b->model.origin + lo.cast<double>(),
                     h = b->model.origin + hi.cast<double>();
      EXPECT_NEAR(l.x(), r.x0, 1e-4);
      EXPECT_NEAR(l.y(), r.y0, 1e-4);
      EXPECT_NEAR(h.x(), r.x1, 1e-4);
      EXPECT_NEAR(h.y(), r.y1, 1e-4);
      EXPECT_NEAR(l.z(), room.floorZ, 1e-4);
      EXPECT_NEAR(h.z(), room.ceilingZ, 1e-4);
      EXPECT_NEAR(space.volumeM3, (r.x1 - r.x0) * (r.y1 - r.y0) * (room.ceilingZ - room.floorZ),
                  1e-6);
    }
  }
}

/// Samples a box (grown by `margin`) on a grid of at most `step`; all samples inside `index`.
bool enclosed(const Box& box, double margin, const BoxIndex& index, double step = 0.025) {
  const Vector3d lo = box.lo.array() - margin, hi = box.hi.array() + margin;
  int n[3];
  for (int k = 0; k < 3; ++k) n[k] = std::max(1, int(std::ceil((hi[k] - lo[k]) / step)));
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k) {
        const Vector3d p(lo.x() + (hi.x() - lo.x()) * i / n[0],
                         lo.y() + (hi.y() - lo.y()) * j / n[1],
                         lo.z() + (hi.z() - lo.z()) * k / n[2]);
        if (!index.find(p)) return false;
      }
  return true;
}

TEST(BuildingSynth, HiddenElementsAreEnclosed) {
  for (const SynthBuilding* b : variants()) {
    SCOPED_TRACE(label(*b));
    const Model& m = b->model;
    const std::vector<Box> boxes = boxesOf(m);
    const BoxIndex walls(boxes, [&](const Box& x) {
      return m.elements[x.element].type == "IfcWall" &&
             m.elements[x.element].name.find("Exterior") != std::string::npos;
    });
    const BoxIndex slabs(boxes, ofType(m, {"IfcSlab"}));
    int pipes = 0, ducts = 0;
    for (const Box& box : boxes) {
      const ModelElement& e = m.elements[box.element];
      if (e.type == "IfcPipeSegment") {
        ++pipes;
        EXPECT_TRUE(enclosed(box, 0.05, walls)) << e.name << " is not inside an exterior wall";
        EXPECT_NEAR((box.hi - box.lo).head<2>().minCoeff(), 0.05, 1e-4);
      } else if (e.type == "IfcDuctSegment" && e.name.find("Concealed") != std::string::npos) {
        ++ducts;
        EXPECT_TRUE(enclosed(box, 0.05, slabs)) << e.name << " is not inside the roof slab";
      }
    }
    if (b->options.rooms > 1) {
      EXPECT_GT(ducts, 0);  // Above the corridors.
    }
    if (b->options.rooms >= 16) {
      EXPECT_GT(pipes, 0);
    }
  }
  const SynthBuilding plain = make(SynthKind::Apartment, 16, 1, false);
  for (const ModelElement& e : plain.model.elements) {
    EXPECT_NE(e.type, "IfcPipeSegment");
    EXPECT_EQ(e.name.find("Concealed"), std::string::npos);
  }
}

TEST(BuildingSynth, FurnitureAndFittingsStandInsideRooms) {
  for (const SynthBuilding* b : variants()) {
    SCOPED_TRACE(label(*b));
    const Model& m = b->model;
    const std::vector<Box> boxes = boxesOf(m);
    std::vector<Rect> rects;
    for (const TruthRoom& room : b->rooms) rects.push_back(rectOf(room));
    std::map<std::string, int> counts;
    for (const Box& box : boxes) {
      const ModelElement& e = m.elements[box.element];
      ++counts[e.type];
      if (e.type != "IfcFurnishingElement" && e.type != "IfcBuildingElementProxy" &&
          e.type != "IfcColumn" && e.type != "IfcDoor")
        continue;
      bool inside = false;
      for (const Rect& r : rects)
        inside = inside ||
                 (insideRect(r, box.lo.x(), box.lo.y()) && insideRect(r, box.hi.x(), box.hi.y()));
      EXPECT_TRUE(inside) << e.name << " is not inside a room";
      EXPECT_GE(box.lo.z(), -kEps) << e.name;
      if (e.type == "IfcFurnishingElement") {
        EXPECT_GE(box.hi.z() - box.lo.z(), 0.4 - kEps) << e.name;
        EXPECT_LE(box.hi.z() - box.lo.z(), 2.0 + kEps) << e.name;
      }
    }
    for (const char* type : {"IfcSlab", "IfcWall", "IfcWindow", "IfcFurnishingElement"})
      EXPECT_GT(counts[type], 0) << type;
    if (b->options.rooms >= 5) {
      EXPECT_GT(counts["IfcDoor"], 0);
      EXPECT_GT(counts["IfcColumn"], 0);
    }
    if (b->options.kind == SynthKind::Lab && b->options.rooms > 1) {
      int hanging = 0;
      for (const Box& box : boxes) {
        const ModelElement& e = m.elements[box.element];
        if (e.type == "IfcDuctSegment" && e.name.find("400x300") != std::string::npos) {
          ++hanging;
          EXPECT_NEAR(box.hi.z(), 3.2 - 0.3, 1e-5);
        }
      }
      EXPECT_GT(hanging, 0);
    }
  }
}

TEST(BuildingSynth, GlobalIdsAreUniqueIfcIds) {
  const char* alphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";
  for (const SynthBuilding* b : variants()) {
    SCOPED_TRACE(label(*b));
    std::set<std::string> ids;
    std::vector<std::string> all;
    for (const ModelElement& e : b->model.elements) {
      all.push_back(e.globalId);
      EXPECT_EQ(e.storey, "Level 0");
      EXPECT_FALSE(e.name.empty());
    }
    for (const ModelSpace& s : b->model.spaces) all.push_back(s.globalId);
    for (const std::string& id : all) {
      ASSERT_EQ(id.size(), 22u) << id;
      EXPECT_NE(std::strchr("0123", id[0]), nullptr) << id;
      for (char c : id) EXPECT_NE(std::strchr(alphabet, c), nullptr) << id;
      EXPECT_TRUE(ids.insert(id).second) << "duplicate " << id;
    }
  }
}

}  // namespace
}  // namespace plumb
