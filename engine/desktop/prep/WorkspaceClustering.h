#pragma once
// Grouping probes into workspaces (rooms) from their visibility graph.
//
// 1. Louvain communities of the visible sight lines: rooms are dense in mutual visibility and
//    joined to each other only through doors and openings.
// 2. Communities whose probes see each other along at least `mergeVisibility` of the sight
//    lines tested between them are merged (Louvain cuts long corridors and large halls into
//    pieces that see each other almost fully; two rooms joined by a door rarely do).
// 3. Communities under `minWorkspaceProbes` join the neighbour they see most, or are dropped.

#include <cstdint>
#include <vector>

#include "desktop/prep/VisibilityGraph.h"

namespace plumb {

/// Workspace per navigable probe (0..k-1), or -1 for a dropped probe. Workspaces are numbered
/// by their first probe in lattice order.
std::vector<std::int32_t> clusterWorkspaces(std::uint32_t probeCount, const VisibilityGraph& graph,
                                            const PackParameters& parameters);

}  // namespace plumb
