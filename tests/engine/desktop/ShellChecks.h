#pragma once
// The inner-shell check shared by the preparation tests: the share of pack points that lie
// within 2 mm of a model triangle whose front faces the side the point was seen from (the
// pack normal points toward the probe that saw it).

#include <cstddef>

#include "desktop/model/Model.h"
#include "desktop/raycast/RayScene.h"
#include "headset/pack/Pack.h"

namespace plumb::test {

struct ShellCheck {
  std::size_t points = 0;
  std::size_t onFrontSurface = 0;
  double share() const { return points == 0 ? 0.0 : double(onFrontSurface) / double(points); }
};

inline ShellCheck checkInnerShells(const Model& model, const Pack& pack,
                                   float toleranceM = 0.002f) {
  const RayScene scene(model.mesh);
  ShellCheck out;
  for (const PackWorkspace& ws : pack.workspaces) {
    for (const PackLevel& level : ws.levels) {
      for (std::size_t i = 0; i < level.points.size(); ++i) {
        ++out.points;
        const ClosestPoint c = scene.closest(level.points[i], toleranceM);
        if (!c.found()) continue;
        const Triangle& t = model.mesh.triangles[c.triangle];
        const Vec3f n = (model.mesh.vertices[t[1]] - model.mesh.vertices[t[0]])
                            .cross(model.mesh.vertices[t[2]] - model.mesh.vertices[t[0]]);
        if (n.dot(level.normals[i]) > 0.0f) ++out.onFrontSurface;
      }
    }
  }
  return out;
}

}  // namespace plumb::test
