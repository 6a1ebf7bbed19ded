#pragma once
// IFC (IFC2x3, IFC4) through web-ifc. web-ifc is a WebAssembly library run by Node.js: the
// script import/ifc/ifc-export.mjs writes the geometry and element metadata of a model into a
// small binary file ("PLMIFC01", documented in the script), which this reader loads.
//
// The script folder is found from $PLUMB_IFC_EXPORTER_DIR, then next to the executable
// (../share/plumb/ifc), then in the source tree; Node.js is $PLUMB_NODE or `node` on PATH.

#include <string>

#include "desktop/model/Model.h"
#include "headset/common/Progress.h"

namespace plumb {

Model readIfc(const std::string& path, const Progress& progress);

/// Parses an exporter output file (exposed for tests).
Model readIfcExport(const std::string& exportPath, const std::string& sourcePath);

}  // namespace plumb
