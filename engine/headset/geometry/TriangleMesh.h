#pragma once
// A triangle mesh: vertices in metres and triangles by vertex index, counter-clockwise seen
// from the front. A building model's (desktop Model.h, relative to its origin) and a headset's
// own reconstruction of a room (MeshCapture.h, in the device's world frame) alike.
#include <array>
#include <cstdint>
#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

using Triangle = std::array<std::uint32_t, 3>;  ///< Counter-clockwise seen from the front.

struct TriangleMesh {
  std::vector<Vec3f> vertices;
  std::vector<Triangle> triangles;
};

/// Adds the polygon of `corners` (vertex indices, 3 or more) to `mesh` as a fan of triangles.
inline void addPolygon(TriangleMesh& mesh, const std::vector<std::uint32_t>& corners) {
  for (std::size_t k = 2; k < corners.size(); ++k)
    mesh.triangles.push_back({corners[0], corners[k - 1], corners[k]});
}

}  // namespace plumb
