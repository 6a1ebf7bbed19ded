#pragma once
// glTF 2.0 binary (.glb) export of a Model: for viewers, and for importers that recover the BIM
// structure from node names and extras.
//
// Frame: glTF is Y up, so (x, y, z)_gltf = (x_bim, z_bim, -y_bim). That is a rotation, so the
// counter-clockwise (outward) faces stay counter-clockwise. Positions are written as stored,
// relative to Model::origin, and the origin goes into the root node's translation (converted the
// same way; omitted when zero): BIM = inverse conversion of (root translation + position).
//
// Nodes: a root "Plumb model"; under it one node per storey, "IfcBuildingStorey/<storey>";
// under each storey one node per element with triangles, "<IfcType>/<Name>/<GlobalId>", and one
// per IfcSpace, "IfcSpace/<Name>/<LongName>/<GlobalId>" ('/' inside a part becomes '-').
// Elements and spaces without a storey hang under the root. Every element and space node has
// extras {"ifcType", "globalId", "name", "storey"} (spaces also "longName") and a mesh of the
// same name with one triangle primitive: POSITION (float VEC3 with min/max) and uint32 indices,
// no normals (viewers then shade flat). Materials are by type; glass and spaces are translucent.
//
// One buffer; bufferView 0 holds all positions (byteStride 12), bufferView 1 all indices.

#include <string>

#include "desktop/model/Model.h"

namespace plumb {

/// Writes atomically ("<path>.tmp" then rename); throws Error(WriteFailed, path, reason).
void writeGlb(const Model& model, const std::string& path);

}  // namespace plumb
