#pragma once
// PLY export of pack levels, for CloudCompare, MeshLab or any point viewer.

#include <string>
#include <vector>

#include "headset/pack/Pack.h"

namespace plumb {

/// Writes one binary little-endian PLY per workspace and level into `folder` (created if
/// needed): x, y, z in the BIM frame, nx, ny, nz, and uint element (index into the pack's
/// element table). Coordinates are float, or double when the pack origin is far from zero
/// (large site coordinates). Returns the paths written.
std::vector<std::string> exportPackPly(const Pack& pack, const std::string& folder);

}  // namespace plumb
