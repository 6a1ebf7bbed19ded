#pragma once
// A capture as the headset's own reconstruction of the room: a triangle mesh in the device's
// world frame (the HoloLens spatial-mapping mesh, Quest 3 and Magic Leap 2 scene meshes), in
// metres, with the sensor's path where it is known. A session folder holds it as mesh.ply or
// mesh.obj, and mesh_path.txt with one "timestamp,x,y,z" line per sensor position.
//
// The engine samples the mesh into points with viewpoints and fuses them as it fuses depth
// (ScanFusion::addPoints): each point's viewpoint is the nearest position on the path (its
// normal faces the path), or, with no path, a point in front of its triangle as the mesh's
// winding says (counter-clockwise seen from the front).
#include <cstdint>
#include <string>
#include <vector>

#include "headset/capture/ScanFusion.h"
#include "headset/geometry/TriangleMesh.h"

namespace plumb {

constexpr const char* kMeshPlyName = "mesh.ply";
constexpr const char* kMeshObjName = "mesh.obj";
constexpr const char* kMeshPathName = "mesh_path.txt";

struct SensorSample {
  std::uint64_t timestamp = 0;  ///< FILETIME.
  Vec3d position = Vec3d::Zero();
};

struct MeshCapture {
  TriangleMesh mesh;
  std::vector<SensorSample> path;  ///< Empty when the folder has no mesh_path.txt.
};

/// The mesh file of the session folder `folder` (mesh.ply, else mesh.obj), or "" when none.
std::string meshCaptureFile(const std::string& folder);
/// Reads the mesh and its path. Throws Error naming the file and the line for what it cannot
/// read, Error(FileNotFound) when the folder has no mesh.
MeshCapture readMeshCapture(const std::string& folder);
/// The lines "timestamp,x,y,z" of a sensor path; `label` names it in errors.
std::vector<SensorSample> parseSensorPath(const std::string& text, const std::string& label);

struct MeshSampling {
  float spacingM = 0.02f;  ///< Samples this far apart on the surface (finer than the fusion).
  /// With no path, each point seen from this far in front of its triangle.
  float viewDistanceM = 1.5f;
  float pathStepM = 0.1f;  ///< Path positions closer than this to the last kept are one.
  std::uint64_t seed = 1;
};

/// `capture` sampled into `fusion`: one view per path position, in the path's order (one view
/// with no path). Throws Error(InvalidArgument) for a triangle naming a vertex it has not.
void addMeshCapture(const MeshCapture& capture, ScanFusion& fusion,
                    const MeshSampling& sampling = {});
/// The same into a fusion of its own.
FusedScan fuseMeshCapture(const MeshCapture& capture, const FusionOptions& fusion = {},
                          const MeshSampling& sampling = {});

}  // namespace plumb
