#include "desktop/prep/SpaceContainment.h"

namespace plumb {

SpaceContainment::SpaceContainment(const std::vector<ModelSpace>& spaces) {
  TriangleMesh all;
  for (std::uint32_t s = 0; s < spaces.size(); ++s) {
    const auto base = std::uint32_t(all.vertices.size());
    const TriangleMesh& mesh = spaces[s].mesh;
    all.vertices.insert(all.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    for (const Triangle& t : mesh.triangles) {
      all.triangles.push_back({base + t[0], base + t[1], base + t[2]});
      triangleSpace_.push_back(s);
    }
  }
  if (!all.triangles.empty()) scene_ = std::make_unique<RayScene>(all);
}

std::int32_t SpaceContainment::spaceAt(const Vec3f& point) const {
  if (scene_ == nullptr) return -1;
  const Vec3f up = Vec3f::UnitZ();
  const RayHit above = scene_->intersect(point, up);
  const RayHit below = scene_->intersect(point, -up);
  if (!above.hit() || !below.hit()) return -1;
  const std::uint32_t a = triangleSpace_[above.triangle];
  const std::uint32_t b = triangleSpace_[below.triangle];
  // Inside a closed, outward-facing boundary both rays leave through back faces. Some
  // authoring tools write space boundaries inward: accept a consistent pair either way.
  const bool backAbove = !above.frontFace(up), backBelow = !below.frontFace(-up);
  if (a != b || backAbove != backBelow) return -1;
  return std::int32_t(a);
}

RayHit SpaceContainment::boundaryHit(const Vec3f& origin, const Vec3f& direction) const {
  if (scene_ == nullptr) return {};
  return scene_->intersect(origin, direction);
}

RayHit SpaceContainment::boundaryHitFromInside(const Vec3f& point, const Vec3f& direction) const {
  if (spaceAt(point) < 0) return {};
  return boundaryHit(point, direction);
}

}  // namespace plumb
