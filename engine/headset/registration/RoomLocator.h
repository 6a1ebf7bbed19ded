#pragma once
// Which workspace a place is in: the workspace whose probes (the pack's standing places, one per
// grid step of its plan) lie nearest it, within 2 m. A walk names the rooms it enters with it,
// and a walk's review the rooms each element was seen from.

#include <cstdint>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "headset/pack/Pack.h"

namespace plumb {

class RoomLocator {
 public:
  explicit RoomLocator(const Pack& pack);
  /// The workspace at `place` (pack frame: relative to the pack's origin), or -1 when no probe
  /// lies within 2 m of it.
  int at(const Vec3f& place) const;

 private:
  static constexpr float kReachM = 2.0f;
  struct Probe {
    Vec3f place;
    int workspace;
  };
  static std::tuple<std::int64_t, std::int64_t, std::int64_t> cell(const Vec3f& p);
  static std::int64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z);
  std::unordered_map<std::int64_t, std::vector<Probe>> cells_;
};

}  // namespace plumb
