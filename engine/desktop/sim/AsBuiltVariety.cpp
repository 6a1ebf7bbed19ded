#include "desktop/sim/AsBuiltVariety.h"

#include <algorithm>
#include <array>
#include <random>

#include <Eigen/Geometry>

namespace plumb {

RoomElements roomElements(const Model& model, const PackWorkspace& workspace) {
  const Eigen::AlignedBox3f room(workspace.boundsMin - Vec3f::Constant(0.3f),
                                 workspace.boundsMax + Vec3f::Constant(0.3f));
  RoomElements out;
  const std::vector<Eigen::AlignedBox3f> boxes = elementBounds(model);
  for (std::uint32_t e = 0; e < boxes.size(); ++e) {
    const Eigen::AlignedBox3f& b = boxes[e];
    if (b.isEmpty() || !room.intersects(b)) continue;
    const Vec3f size = b.sizes();
    const float thin = std::min(size.x(), size.y()), longSide = std::max(size.x(), size.y());
    if (size.z() > 2.0f && thin < 0.4f && longSide > 1.0f) {
      out.walls.push_back({e, size.x() < size.y() ? Vec3f::UnitX() : Vec3f::UnitY()});
    } else if (size.maxCoeff() < 2.5f && size.minCoeff() > 0.02f) {
      out.small.push_back(e);
    }
  }
  return out;
}

DeviationSpec drawAsBuilt(const Model& model, const PackWorkspace& workspace, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> unit(0, 1);
  const auto pick = [&](std::size_t n) { return std::size_t(unit(rng) * float(n)) % n; };
  const RoomElements elements = roomElements(model, workspace);
  DeviationSpec spec;
  spec.seed = rng();
  if (!elements.walls.empty()) {
    const RoomElements::Wall& wall = elements.walls[pick(elements.walls.size())];
    const float offset = (0.015f + 0.085f * unit(rng)) * (unit(rng) < 0.5f ? -1.0f : 1.0f);
    spec.move.push_back({model.elements[wall.element].globalId, offset * wall.thicknessAxis});
  }
  if (!elements.small.empty() && unit(rng) < 0.5f)
    spec.remove.push_back(model.elements[elements.small[pick(elements.small.size())]].globalId);
  constexpr std::array<const char*, 3> kClutter{"box", "pallet", "person"};
  const int pieces = unit(rng) < 0.5f ? 1 : 2;
  for (int k = 0; k < pieces; ++k) {
    ClutterRequest c;
    c.kind = kClutter[pick(kClutter.size())];
    if (c.kind == "box") c.sizeM = Vec3f(0.6f + 0.6f * unit(rng), 0.6f, 0.5f + 0.7f * unit(rng));
    spec.clutter.push_back(c);
  }
  return spec;
}

}  // namespace plumb
