#pragma once
// The route of a simulated walkthrough: from a room of the building, through its doors and
// corridors (and stairs, where the pack's probes reach them), into one room after another,
// until the walk is long enough and has entered enough rooms. Each leg ends where the walker
// stops to look around a room.
//
// Frame: the model's mesh frame (BIM relative to the model origin), metres, Z up.

#include <cstdint>
#include <string>
#include <vector>

#include "desktop/model/Model.h"
#include "headset/pack/Pack.h"

namespace plumb {

struct WalkRouteOptions {
  double minLengthM = 50.0;
  int minRooms = 8;  ///< Workspaces entered, the first included.
  std::uint64_t seed = 1;
};

struct WalkRoute {
  std::vector<Vec3f> corners;      ///< The path the walker takes, at floor level.
  std::vector<std::size_t> stops;  ///< Corners where the walker stops and looks around.
  /// The places to stand the path passes (about every half metre), each with its workspace:
  /// where the walker is, room by room.
  std::vector<Vec3f> trail;
  std::vector<int> trailWorkspaces;
  std::vector<int> rooms;              ///< Workspaces in the order the walk first enters them.
  std::vector<std::string> openDoors;  ///< GlobalIds of the doors the walk goes through.
  double lengthM = 0;
  /// The workspace of the trail place nearest `floor`.
  int workspaceAt(const Vec3f& floor) const;
};

/// True for an element that is a door (IfcDoor and its subtypes, or a name that says so in a
/// format without types): the walk opens it to go through.
bool isDoor(const ModelElement& element);

/// True for an element one walks up and down on: a stair, its flights, a ramp (or a name that
/// says stair in a format without types).
bool isStair(const ModelElement& element);

/// `model` without the leaves of its doors: every door, or only those `only` names (by
/// GlobalId). A door the walker opened is not a deviation of the site.
Model withDoorsOpen(const Model& model, const std::vector<std::string>* only = nullptr);

/// Plans a walk through `model` among the workspaces of `pack`. Throws Error(InvalidArgument)
/// when no walkable part of the building holds `minRooms` workspaces, or two (the message says
/// how many the largest holds).
WalkRoute planWalkRoute(const Model& model, const Pack& pack, const WalkRouteOptions& options);

}  // namespace plumb
