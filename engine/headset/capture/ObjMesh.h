#pragma once
// Reading a Wavefront OBJ mesh as headsets export their spatial mapping and scene meshes:
// "v x y z" vertices and "f" faces (indices from 1, negative from the end, "v/vt/vn" forms),
// polygons split into triangles; every other line (normals, texture coordinates, groups,
// materials) is skipped. A line that cannot be read raises Error(FileUnreadable) naming the
// file and the line.
#include <string>

#include "headset/geometry/TriangleMesh.h"

namespace plumb {

TriangleMesh readObjMesh(const std::string& path);
/// The same from the file's text; `label` names it in errors.
TriangleMesh parseObjMesh(const std::string& text, const std::string& label);

}  // namespace plumb
