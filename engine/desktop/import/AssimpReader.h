#pragma once
// The assimp-backed reader (FBX, OBJ, glTF/GLB, DAE, PLY, STL). Only ModelImporter and the
// Gazebo reader use it; no assimp type leaves import/AssimpReader.cpp.

#include <string>
#include <vector>

#include "desktop/import/ModelImporter.h"

namespace plumb {

bool isAssimpFormat(const std::string& lowercaseExtension);

Model readWithAssimp(const std::string& path, const std::string& lowercaseExtension,
                     const ImportOptions& options);

/// One mesh file placed in the BIM frame by `bimFromFile` (column-vector 4x4, metres), for
/// readers that compose several files (Gazebo worlds).
struct PlacedMeshFile {
  std::string path;
  Eigen::Matrix4d bimFromFile = Eigen::Matrix4d::Identity();
  std::string elementName;  ///< Name for the element(s) it yields.
};

/// Reads every file of `parts` into one builder, one element per mesh node. The files are
/// read in their native axes (no Y-up conversion): the placement says where they go.
void addMeshFiles(const std::vector<PlacedMeshFile>& parts, ModelBuilder& builder);

}  // namespace plumb
