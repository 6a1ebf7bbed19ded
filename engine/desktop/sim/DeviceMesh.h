#pragma once
// The headset's own mesh of a room, as the simulator makes it from a depth sweep: what the
// HoloLens spatial-mapping mesh and Quest 3 / Magic Leap 2 scene meshes are like. The depth
// frames are integrated into a truncated signed distance field on a coarse grid and its zero
// surface extracted (marching tetrahedra), which gives triangles of 2 to 8 cm; the surface is
// smoothed, so corners round off; patches of it are missing (holes the device never closed);
// and it lags behind depth: the last frames are not in it yet.
#include <cstdint>
#include <vector>

#include "headset/capture/MeshCapture.h"
#include "headset/capture/Recording.h"

namespace plumb {

struct DeviceMeshOptions {
  float voxelM = 0.05f;       ///< The field's grid: triangles' edges about half of it.
  float truncationM = 0.15f;  ///< How far either side of a surface the field is kept.
  int pixelStride = 2;        ///< Every second pixel of every second row integrated.
  float maxRangeM = 3.5f;     ///< As the depth fusion's range gate.
  double lagS = 1.0;          ///< The last second of frames is not in the mesh yet.
  int smoothingPasses = 2;    ///< Laplacian passes, half a step each.
  double holeShare = 0.05;    ///< Share of the surface lost to holes...
  float holeRadiusM = 0.25f;  ///< ...of about this radius.
  std::uint64_t seed = 1;
};

/// The device's mesh of what `recording` saw, in its world frame.
TriangleMesh deviceMeshOf(const Recording& recording, const DeviceMeshOptions& options = {});
/// The sensor's path: each frame's rig position.
std::vector<SensorSample> sensorPathOf(const Recording& recording);

/// Writes `mesh` as binary PLY (mesh.ply) and `path` as mesh_path.txt into `folder`, each
/// whole or not at all.
void writeMeshCapture(const std::string& folder, const TriangleMesh& mesh,
                      const std::vector<SensorSample>& path);

}  // namespace plumb
