#include "desktop/eval/WorkspaceScore.h"

#include <set>

#include "desktop/eval/AdjustedRandIndex.h"
#include "desktop/prep/SpaceContainment.h"

namespace plumb {
namespace {

template <class RoomOf>
WorkspaceScore score(const SitePreparation& preparation, RoomOf roomOf) {
  std::vector<std::int32_t> workspaces, rooms, standingWorkspaces, standingRooms;
  std::set<std::int32_t> seen;
  for (std::size_t i = 0; i < preparation.probes.positions.size(); ++i) {
    const std::int32_t w = preparation.workspaceOfProbe[i];
    if (w < 0) continue;
    const std::int32_t r = roomOf(preparation.probes.positions[i]);
    if (r < 0) continue;
    workspaces.push_back(w);
    rooms.push_back(r);
    seen.insert(r);
    if (preparation.standingProbe[i]) {
      standingWorkspaces.push_back(w);
      standingRooms.push_back(r);
    }
  }
  WorkspaceScore out;
  out.adjustedRand = adjustedRandIndex(workspaces, rooms);
  out.adjustedRandStanding = adjustedRandIndex(standingWorkspaces, standingRooms);
  out.probesScored = workspaces.size();
  out.roomsSeen = seen.size();
  return out;
}

}  // namespace

WorkspaceScore scoreAgainstRooms(const SitePreparation& preparation, const Vec3d& origin,
                                 const std::vector<TruthRoomShape>& rooms) {
  return score(preparation,
               [&](const Vec3f& p) { return roomContaining(rooms, origin + p.cast<double>()); });
}

WorkspaceScore scoreAgainstSpaces(const SitePreparation& preparation, const Model& model) {
  const SpaceContainment containment(model.spaces);
  return score(preparation, [&](const Vec3f& p) { return containment.spaceAt(p); });
}

}  // namespace plumb
