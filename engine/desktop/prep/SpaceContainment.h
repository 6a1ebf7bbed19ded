#pragma once
// Which IfcSpace contains a point: the first surfaces met straight up and straight down must
// both be the inside (back) faces of the same space's closed boundary.

#include <cstdint>
#include <memory>
#include <vector>

#include "desktop/raycast/RayScene.h"

namespace plumb {

class SpaceContainment {
 public:
  explicit SpaceContainment(const std::vector<ModelSpace>& spaces);

  /// Index into the spaces given, or -1 when no space contains `point` (model-origin frame).
  std::int32_t spaceAt(const Vec3f& point) const;
  bool empty() const { return scene_ == nullptr; }

  /// The first space boundary met from `origin` along `direction` (no hit when there are no
  /// spaces). Stands in for a floor or ceiling that the building geometry lacks.
  RayHit boundaryHit(const Vec3f& origin, const Vec3f& direction) const;

  /// The boundary along `direction` when `point` lies inside a space, else no hit.
  RayHit boundaryHitFromInside(const Vec3f& point, const Vec3f& direction) const;

 private:
  std::unique_ptr<RayScene> scene_;
  std::vector<std::uint32_t> triangleSpace_;
};

}  // namespace plumb
