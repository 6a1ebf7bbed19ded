#pragma once
// PLY export of pack levels, for CloudCompare, MeshLab or any point viewer.

#include <cstdint>
#include <string>
#include <vector>

#include "headset/pack/Pack.h"

namespace plumb {

/// Writes one binary little-endian PLY per workspace and level into `folder` (created if
/// needed): x, y, z in the BIM frame, nx, ny, nz, and uint element (index into the pack's
/// element table). Coordinates are float, or double when the pack origin is far from zero
/// (large site coordinates). Returns the paths written.
std::vector<std::string> exportPackPly(const Pack& pack, const std::string& folder);

/// Writes the points that have a deviation as one binary little-endian PLY at `path`: x, y, z
/// in the BIM frame (`points` are in the mesh frame, BIM = origin + point), the float property
/// `deviation` (signed, metres, positive in front of the surface) and uint `element` (index into
/// the model's elements). The same values are repeated as `scalar_deviation`, which
/// CloudCompare's command line loads as a scalar field.
void exportDeviationPly(const std::string& path, const std::vector<Vec3f>& points,
                        const std::vector<float>& deviations,
                        const std::vector<std::uint32_t>& elements, const Vec3d& origin,
                        const std::string& comment);

}  // namespace plumb
