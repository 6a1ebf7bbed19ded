#pragma once
// The vector types every part of the engine shares. Coordinates are metres; the frame is
// stated by whoever owns the points (docs/FRAMES.md).

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace plumb {

using Vec3f = Eigen::Vector3f;
using Vec3d = Eigen::Vector3d;

}  // namespace plumb
