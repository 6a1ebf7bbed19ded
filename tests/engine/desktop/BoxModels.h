#pragma once
// Small hand-built models for tests: closed, outward-facing boxes.

#include "desktop/model/Model.h"

namespace plumb::test {

inline void addBox(ModelBuilder& builder, std::uint32_t element, const Vec3d& lo, const Vec3d& hi) {
  std::vector<Vec3d> v;
  v.reserve(8);
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  // Counter-clockwise seen from outside.
  const std::vector<std::uint32_t> idx = {0, 2, 1, 1, 2, 3,   // z = lo
                                          4, 5, 6, 5, 7, 6,   // z = hi
                                          0, 1, 4, 1, 5, 4,   // y = lo
                                          2, 6, 3, 3, 6, 7,   // y = hi
                                          0, 4, 2, 2, 4, 6,   // x = lo
                                          1, 3, 5, 3, 7, 5};  // x = hi
  builder.addTriangles(element, v, idx);
}

inline std::uint32_t addBoxElement(ModelBuilder& builder, const std::string& type,
                                   const std::string& name, const Vec3d& lo, const Vec3d& hi) {
  const std::uint32_t e = builder.addElement({"id-" + name, type, name, "Level 0"});
  addBox(builder, e, lo, hi);
  return e;
}

/// Two rooms of 4 x 4 x 2.7 m side by side along x, joined by a door, with floor and roof
/// slabs, 0.2 m walls, and (when `hiddenPipe`) a pipe running inside the middle wall.
/// `furnish` adds more elements before the model is built.
template <class Furnish>
Model twoRoomModel(bool hiddenPipe, Furnish&& furnish) {
  ModelBuilder b;
  const double t = 0.2, h = 2.7;
  addBoxElement(b, "IfcSlab", "Floor", {-t, -t, -0.25}, {8 + 2 * t, 4 + t, 0});
  addBoxElement(b, "IfcSlab", "Roof", {-t, -t, h}, {8 + 2 * t, 4 + t, h + 0.25});
  addBoxElement(b, "IfcWall", "South", {-t, -t, 0}, {8 + 2 * t, 0, h});
  addBoxElement(b, "IfcWall", "North", {-t, 4, 0}, {8 + 2 * t, 4 + t, h});
  addBoxElement(b, "IfcWall", "West", {-t, 0, 0}, {0, 4, h});
  addBoxElement(b, "IfcWall", "East", {8 + t, 0, 0}, {8 + 2 * t, 4, h});
  // Middle wall at x in [4, 4.2] with a 0.9 x 2.1 m door at y in [1.5, 2.4].
  addBoxElement(b, "IfcWall", "Middle-A", {4, 0, 0}, {4 + t, 1.5, h});
  addBoxElement(b, "IfcWall", "Middle-B", {4, 2.4, 0}, {4 + t, 4, h});
  addBoxElement(b, "IfcWall", "Middle-Lintel", {4, 1.5, 2.1}, {4 + t, 2.4, h});
  if (hiddenPipe)
    addBoxElement(b, "IfcPipeSegment", "Hidden pipe", {4.07, 2.5, 0.3}, {4.13, 3.9, 0.36});
  for (int room = 0; room < 2; ++room) {
    ModelSpace space;
    space.globalId = room == 0 ? "0SpaceA000000000000000" : "0SpaceB000000000000000";
    space.name = room == 0 ? "A101" : "A102";
    space.longName = room == 0 ? "Office" : "Kitchen";
    space.storey = "Level 0";
    const double x0 = room == 0 ? 0 : 4 + t;
    std::vector<Vec3d> v;
    std::vector<std::uint32_t> idx;
    // Reuse the box layout for the space boundary.
    const Vec3d lo(x0, 0, 0), hi(x0 + 4, 4, h);
    v.reserve(8);
    for (int i = 0; i < 8; ++i)
      v.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                     (i & 4) ? hi.z() : lo.z());
    idx = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
           2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    b.addSpace(space, v, idx);
  }
  furnish(b);
  Model m = b.build("two-rooms", "test");
  m.sha256 = "test";
  return m;
}

inline Model twoRoomModel(bool hiddenPipe) {
  return twoRoomModel(hiddenPipe, [](ModelBuilder&) {});
}

/// A closed, empty rectangular room of 6 x 4 x 2.8 m: turned by 180 degrees it looks the same.
inline Model symmetricRoomModel() {
  ModelBuilder b;
  const double t = 0.2, h = 2.8, w = 6, d = 4;
  addBoxElement(b, "IfcSlab", "Floor", {-t, -t, -t}, {w + t, d + t, 0});
  addBoxElement(b, "IfcSlab", "Roof", {-t, -t, h}, {w + t, d + t, h + t});
  addBoxElement(b, "IfcWall", "South", {-t, -t, 0}, {w + t, 0, h});
  addBoxElement(b, "IfcWall", "North", {-t, d, 0}, {w + t, d + t, h});
  addBoxElement(b, "IfcWall", "West", {-t, 0, 0}, {0, d, h});
  addBoxElement(b, "IfcWall", "East", {w, 0, 0}, {w + t, d, h});
  return b.build("symmetric-room", "synthetic");
}

/// Two closed rooms of 5 x 3.5 x 2.7 m, each with a column near one corner and a cabinet along
/// the same long wall (so neither looks the same turned), 12 m apart. The second is the first
/// turned 180 degrees, as the two units of a duplex are; with `longerSecond` it is 1.2 m longer,
/// and no twin.
inline Model twinRoomsModel(bool longerSecond = false) {
  ModelBuilder b;
  const double t = 0.2, h = 2.7, d = 3.5;
  const auto room = [&](double w, bool turned, double offsetX, const std::string& tag) {
    // (x, y) in the room's own frame; turned: 180 degrees about the room's centre.
    const auto box = [&](const std::string& type, const std::string& name, Vec3d lo, Vec3d hi) {
      if (turned) {
        const Vec3d l(w - hi.x(), d - hi.y(), lo.z()), u(w - lo.x(), d - lo.y(), hi.z());
        lo = l;
        hi = u;
      }
      addBoxElement(b, type, name + " " + tag, lo + Vec3d(offsetX, 0, 0),
                    hi + Vec3d(offsetX, 0, 0));
    };
    box("IfcSlab", "Floor", {-t, -t, -t}, {w + t, d + t, 0});
    box("IfcSlab", "Roof", {-t, -t, h}, {w + t, d + t, h + t});
    box("IfcWall", "South", {-t, -t, 0}, {w + t, 0, h});
    box("IfcWall", "North", {-t, d, 0}, {w + t, d + t, h});
    box("IfcWall", "West", {-t, 0, 0}, {0, d, h});
    box("IfcWall", "East", {w, 0, 0}, {w + t, d, h});
    box("IfcColumn", "Column", {0.6, 0.5, 0}, {1.1, 1.0, h});
    box("IfcFurnishingElement", "Cabinet", {w - 2.0, 0, 0}, {w - 0.8, 0.6, 0.9});
  };
  room(5.0, false, 0.0, "A");
  room(longerSecond ? 6.2 : 5.0, true, 12.0, "B");
  return b.build(longerSecond ? "two-rooms-unlike" : "twin-rooms", "synthetic");
}

/// Twin rooms joined by a door: room B is room A turned 180 degrees about the door's middle, so
/// that a scan of one fits the other (and the building as a whole has the same two poses). A
/// walk from one room into the other can only tell them apart by where it came from.
inline Model twinRoomsThroughADoorModel() {
  ModelBuilder b;
  const double t = 0.2, h = 2.7, w = 6.0, d = 4.5;
  const double cx = w + t / 2, cy = 1.95;  // the door's middle: the turn's centre
  const auto room = [&](bool turned, const std::string& tag) {
    const auto box = [&](const std::string& type, const std::string& name, Vec3d lo, Vec3d hi) {
      if (turned) {
        const Vec3d l(2 * cx - hi.x(), 2 * cy - hi.y(), lo.z()),
            u(2 * cx - lo.x(), 2 * cy - lo.y(), hi.z());
        lo = l;
        hi = u;
      }
      addBoxElement(b, type, name + " " + tag, lo, hi);
    };
    box("IfcSlab", "Floor", {-t, -t, -t}, {w + t / 2, d + t, 0});
    box("IfcSlab", "Roof", {-t, -t, h}, {w + t / 2, d + t, h + t});
    box("IfcWall", "North", {-t, d, 0}, {w + t / 2, d + t, h});
    box("IfcWall", "South", {-t, -t, 0}, {w + t / 2, 0, h});
    box("IfcWall", "West", {-t, 0, 0}, {0, d, h});
    box("IfcWall", "East south", {w, 0, 0}, {w + t / 2, 1.5, h});  // the door: y 1.5 to 2.4
    box("IfcWall", "East north", {w, 2.4, 0}, {w + t / 2, d, h});
    box("IfcWall", "Lintel", {w, 1.5, 2.1}, {w + t / 2, 2.4, h});
    box("IfcColumn", "Column", {0.8, 2.9, 0}, {1.3, 3.4, h});
    box("IfcFurnishingElement", "Cabinet", {w - 2.5, d - 0.6, 0}, {w - 1.3, d, 0.9});
    box("IfcFurnishingElement", "Shelf", {1.0, 0, 0}, {2.2, 0.4, 1.8});
  };
  room(false, "A");
  room(true, "B");
  return b.build("twin-rooms-through-a-door", "synthetic");
}

}  // namespace plumb::test
