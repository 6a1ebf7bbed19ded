#pragma once
// Plain point-cloud data shared by the engine. Coordinates are metres; the frame is stated by
// whoever owns the cloud (BIM frame relative to a pack origin, or a headset world frame).

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace plumb {

using Vec3f = Eigen::Vector3f;
using Vec3d = Eigen::Vector3d;

struct PointCloud {
  std::vector<Vec3f> points;
  std::vector<Vec3f> normals;  ///< Empty, or one unit normal per point.

  std::size_t size() const { return points.size(); }
  bool hasNormals() const { return normals.size() == points.size() && !points.empty(); }
};

}  // namespace plumb
