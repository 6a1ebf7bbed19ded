#pragma once
// Gazebo SDF worlds (.world): a world places models, each model's model.sdf names its visual
// mesh (usually DAE). Robotics simulation houses come this way, not as BIM.

#include <string>

#include "desktop/import/ModelImporter.h"

namespace plumb {

/// Reads the world at `path`. Model files are looked up as Gazebo does (`models/NAME/model.sdf`
/// beside the world) and in a flat folder (`PREFIX_SUFFIX.model.sdf` beside the world, for
/// `model://aws_robomaker_residential_SUFFIX`). Models that cannot be found are skipped and
/// listed in Model::warnings.
Model readGazeboWorld(const std::string& path, const ImportOptions& options);

}  // namespace plumb
