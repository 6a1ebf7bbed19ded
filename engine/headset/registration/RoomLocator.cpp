#include "headset/registration/RoomLocator.h"

#include <cmath>

namespace plumb {

RoomLocator::RoomLocator(const Pack& pack) {
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    for (const Vec3f& p : pack.workspaces[w].probes) {
      const auto [x, y, z] = cell(p);
      cells_[cellKey(x, y, z)].push_back({p, int(w)});
    }
  }
}

int RoomLocator::at(const Vec3f& place) const {
  int room = -1;
  float nearest = kReachM * kReachM;
  const auto [cx, cy, cz] = cell(place);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(cellKey(cx + dx, cy + dy, cz + dz));
        if (it == cells_.end()) continue;
        for (const Probe& probe : it->second) {
          const float d = (probe.place - place).squaredNorm();
          if (d < nearest) {
            nearest = d;
            room = probe.workspace;
          }
        }
      }
  return room;
}

std::tuple<std::int64_t, std::int64_t, std::int64_t> RoomLocator::cell(const Vec3f& p) {
  return {std::int64_t(std::floor(p.x() / kReachM)), std::int64_t(std::floor(p.y() / kReachM)),
          std::int64_t(std::floor(p.z() / kReachM))};
}

std::int64_t RoomLocator::cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (x & 0x1fffff) | ((y & 0x1fffff) << 21) | ((z & 0x1fffff) << 42);
}

}  // namespace plumb
