#pragma once
// How well the probe workspaces match real rooms: the adjusted Rand index between workspace
// labels and room labels over the probes that lie in a room and in a workspace.

#include "desktop/eval/RoomTruth.h"
#include "desktop/model/Model.h"
#include "desktop/prep/SitePreparation.h"

namespace plumb {

struct WorkspaceScore {
  double adjustedRand = 0;
  std::size_t probesScored = 0;     ///< Probes inside a room and in a workspace.
  std::size_t roomsSeen = 0;        ///< Rooms holding at least one scored probe.
  double adjustedRandStanding = 0;  ///< The same over standing probes only (the clustered ones).
};

/// Against generated truth rooms (truth.json).
WorkspaceScore scoreAgainstRooms(const SitePreparation& preparation, const Vec3d& origin,
                                 const std::vector<TruthRoomShape>& rooms);

/// Against the model's IfcSpace volumes (containment of each probe).
WorkspaceScore scoreAgainstSpaces(const SitePreparation& preparation, const Model& model);

}  // namespace plumb
