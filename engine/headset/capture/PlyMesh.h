#pragma once
// Reading a PLY mesh as headsets and their tools export it (Paul Bourke's PLY description):
// ASCII, binary little-endian or big-endian; a "vertex" element with x, y and z of any scalar
// type among its properties, a "face" element with a list of vertex indices ("vertex_indices"
// or "vertex_index"), polygons split into triangles; other elements and properties (normals,
// colours, edges) are read past. Every count and index is checked against the file: a file
// that lies raises Error(FileUnreadable or Truncated) naming it, never a crash.
#include <string>

#include "headset/geometry/TriangleMesh.h"

namespace plumb {

TriangleMesh readPlyMesh(const std::string& path);
/// The same from the file's bytes; `label` names it in errors.
TriangleMesh parsePlyMesh(const std::string& bytes, const std::string& label);

}  // namespace plumb
