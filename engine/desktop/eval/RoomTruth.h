#pragma once
// Ground-truth rooms of a generated building (truth.json from `plumb synth`), and the room
// each probe stands in, for scoring workspaces.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "headset/geometry/PointCloud.h"

namespace plumb {

struct TruthRoomShape {
  std::string id;
  std::string name;
  std::vector<Eigen::Vector2d> footprint;  ///< BIM frame.
  double floorZ = 0;
  double ceilingZ = 0;
};

/// Reads the "rooms" of a truth.json. Throws Error naming the file.
std::vector<TruthRoomShape> readTruthRooms(const std::string& path);

/// Index of the room containing `bimPoint`, or -1.
std::int32_t roomContaining(const std::vector<TruthRoomShape>& rooms, const Vec3d& bimPoint);

}  // namespace plumb
