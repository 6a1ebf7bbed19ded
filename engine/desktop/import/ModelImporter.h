#pragma once
// Loading building models into a Model (desktop side). One entry point; each format's reader is
// hidden behind it: web-ifc (IFC2x3, IFC4), assimp (FBX, OBJ, glTF/GLB, DAE, PLY, STL) and the
// Gazebo world reader (an SDF .world placing DAE meshes).

#include <string>

#include "desktop/model/Model.h"
#include "headset/common/Progress.h"

namespace plumb {

enum class UpAxis { Auto, Y, Z };

struct ImportOptions {
  /// The file's up axis. Auto: IFC, Gazebo worlds and STL/PLY/OBJ are taken as Z up (the CAD
  /// and BIM convention); glTF is Y up by its specification; DAE and FBX say it in the file.
  UpAxis upAxis = UpAxis::Auto;
};

/// Reads `path`. Throws Error(FileNotFound | UnsupportedFormat | FileUnreadable | ExternalTool)
/// naming the file and the reason. The model's sha256 is that of the file's bytes.
Model importModel(const std::string& path, const ImportOptions& options = {},
                  const Progress& progress = {});

/// A stable 22-character IFC-style GlobalId made from `seedText` (for formats without ids).
std::string syntheticGlobalId(const std::string& seedText);

/// Hex SHA-256 of a file's bytes.
std::string fileSha256(const std::string& path);

}  // namespace plumb
