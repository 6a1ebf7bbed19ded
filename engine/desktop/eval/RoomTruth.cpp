#include "desktop/eval/RoomTruth.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "headset/common/Error.h"

namespace plumb {

std::vector<TruthRoomShape> readTruthRooms(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::FileNotFound, path, "cannot open the truth file");
  const nlohmann::json root = nlohmann::json::parse(in, nullptr, false);
  if (root.is_discarded() || !root.contains("rooms") || !root["rooms"].is_array())
    throw Error(ErrorCode::FileUnreadable, path, "not a truth file (no \"rooms\" array)");
  std::vector<TruthRoomShape> rooms;
  try {
    for (const nlohmann::json& r : root["rooms"]) {
      TruthRoomShape room;
      room.id = r.at("id").get<std::string>();
      room.name = r.at("name").get<std::string>();
      room.floorZ = r.at("floor").get<double>();
      room.ceilingZ = r.at("ceiling").get<double>();
      for (const nlohmann::json& p : r.at("footprint"))
        room.footprint.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
      rooms.push_back(std::move(room));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::FileUnreadable, path, std::string("bad room entry: ") + e.what());
  }
  return rooms;
}

std::int32_t roomContaining(const std::vector<TruthRoomShape>& rooms, const Vec3d& p) {
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    const TruthRoomShape& room = rooms[r];
    if (p.z() < room.floorZ || p.z() > room.ceilingZ) continue;
    bool inside = false;
    const auto& poly = room.footprint;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
          p.x() <
              (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) +
                  poly[i].x())
        inside = !inside;
    }
    if (inside) return std::int32_t(r);
  }
  return -1;
}

}  // namespace plumb
