#include "desktop/sim/AsBuiltVariety.h"

#include <algorithm>
#include <array>
#include <random>
#include <string>
#include <unordered_map>

#include <Eigen/Geometry>

namespace plumb {

namespace {

// How many of the workspace's base-level shell points (the fine level's when the base level is
// not loaded) each model element holds.
std::vector<std::size_t> seenPoints(const Model& model, const Pack& pack, std::size_t workspace) {
  std::unordered_map<std::string, std::uint32_t> byId;
  for (std::uint32_t e = 0; e < model.elements.size(); ++e) byId[model.elements[e].globalId] = e;
  std::vector<std::size_t> seen(model.elements.size(), 0);
  const PackWorkspace& room = pack.workspaces[workspace];
  const PackLevel& base = room.level(PackLevelId::Base);
  const PackLevel& level = base.elements.empty() ? room.level(PackLevelId::Fine) : base;
  for (const std::uint32_t p : level.elements) {
    if (p >= pack.elements.size()) continue;
    const auto it = byId.find(pack.elements[p].globalId);
    if (it != byId.end()) ++seen[it->second];
  }
  return seen;
}

}  // namespace

RoomElements roomElements(const Model& model, const Pack& pack, std::size_t workspace) {
  const std::vector<std::size_t> seen = seenPoints(model, pack, workspace);
  RoomElements out;
  const std::vector<Eigen::AlignedBox3f> boxes = elementBounds(model);
  for (std::uint32_t e = 0; e < boxes.size(); ++e) {
    const Eigen::AlignedBox3f& b = boxes[e];
    if (b.isEmpty() || seen[e] < RoomElements::kMinSeenPoints) continue;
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

DeviationSpec drawAsBuilt(const Model& model, const Pack& pack, std::size_t workspace,
                          std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> unit(0, 1);
  const auto pick = [&](std::size_t n) { return std::size_t(unit(rng) * float(n)) % n; };
  const RoomElements elements = roomElements(model, pack, workspace);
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
