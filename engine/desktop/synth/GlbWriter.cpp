#include "desktop/synth/GlbWriter.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "headset/common/AtomicFile.h"

namespace plumb {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

struct Material {
  const char* name;
  float r, g, b, a;
};

const Material kMaterials[] = {
    {"Wall", 0.86f, 0.85f, 0.81f, 1.0f},   {"Slab", 0.62f, 0.62f, 0.64f, 1.0f},
    {"Glass", 0.55f, 0.75f, 0.92f, 0.35f}, {"Door", 0.56f, 0.39f, 0.23f, 1.0f},
    {"Column", 0.76f, 0.76f, 0.79f, 1.0f}, {"Furniture", 0.66f, 0.51f, 0.36f, 1.0f},
    {"Proxy", 0.90f, 0.56f, 0.20f, 1.0f},  {"Services", 0.80f, 0.22f, 0.20f, 1.0f},
    {"Space", 0.30f, 0.80f, 0.40f, 0.15f}, {"Other", 0.70f, 0.70f, 0.70f, 1.0f},
};

int materialFor(const std::string& type) {
  static const std::map<std::string, int> byType = {
      {"IfcWall", 0},        {"IfcWallStandardCase", 0},
      {"IfcCurtainWall", 0}, {"IfcSlab", 1},
      {"IfcRoof", 1},        {"IfcCovering", 1},
      {"IfcWindow", 2},      {"IfcPlate", 2},
      {"IfcDoor", 3},        {"IfcColumn", 4},
      {"IfcBeam", 4},        {"IfcFurnishingElement", 5},
      {"IfcFurniture", 5},   {"IfcBuildingElementProxy", 6},
      {"IfcPipeSegment", 7}, {"IfcDuctSegment", 7},
      {"IfcFlowSegment", 7}, {"IfcSpace", 8},
  };
  const auto it = byType.find(type);
  return it == byType.end() ? 9 : it->second;
}

std::string part(std::string s) {
  std::replace(s.begin(), s.end(), '/', '-');
  return s;
}

void appendU32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(char((v >> (8 * k)) & 0xffu));
}

void appendF32(std::string& out, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  appendU32(out, bits);
}

class GlbBuilder {
 public:
  /// Adds a mesh of the given triangles; vertices in the BIM frame relative to the origin;
  /// `material` indexes kMaterials.
  int addMesh(const std::string& name, const std::vector<Vec3f>& vertices,
              const std::vector<std::uint32_t>& indices, int material) {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
    Eigen::Vector3f hi = -lo;
    const std::size_t firstVertex = vertexCount_;
    for (const Vec3f& v : vertices) {
      const Eigen::Vector3f g(v.x(), v.z(), 0.0f - v.y());
      for (int k = 0; k < 3; ++k) appendF32(positions_, g[k]);
      lo = lo.cwiseMin(g);
      hi = hi.cwiseMax(g);
    }
    vertexCount_ += vertices.size();
    const std::size_t firstIndex = indexCount_;
    for (std::uint32_t i : indices) appendU32(indices_, i);
    indexCount_ += indices.size();

    const int position = int(accessors_.size());
    accessors_.push_back({{"bufferView", 0},
                          {"byteOffset", firstVertex * 12},
                          {"componentType", kFloat},
                          {"count", vertices.size()},
                          {"type", "VEC3"},
                          {"min", {lo.x(), lo.y(), lo.z()}},
                          {"max", {hi.x(), hi.y(), hi.z()}}});
    const int index = int(accessors_.size());
    accessors_.push_back({{"bufferView", 1},
                          {"byteOffset", firstIndex * 4},
                          {"componentType", kUnsignedInt},
                          {"count", indices.size()},
                          {"type", "SCALAR"}});
    // Only the materials in use are written, in order of first use.
    auto used = std::find(materials_.begin(), materials_.end(), material);
    if (used == materials_.end()) used = materials_.insert(materials_.end(), material);
    Json primitive = {{"attributes", {{"POSITION", position}}},
                      {"indices", index},
                      {"material", used - materials_.begin()},
                      {"mode", 4}};
    meshes_.push_back({{"name", name}, {"primitives", Json::array({primitive})}});
    return int(meshes_.size()) - 1;
  }

  /// Adds a node and returns its index.
  int addNode(Json node) {
    nodes_.push_back(std::move(node));
    return int(nodes_.size()) - 1;
  }
  void addChild(int parent, int child) { nodes_[std::size_t(parent)]["children"].push_back(child); }

  std::string glb() const {
    Json gltf;
    gltf["asset"] = {{"version", "2.0"}, {"generator", "Plumb"}};
    gltf["scene"] = 0;
    gltf["scenes"] = Json::array({Json{{"name", "Plumb model"}, {"nodes", Json::array({0})}}});
    gltf["nodes"] = nodes_;
    Json materials = Json::array();
    for (int used : materials_) {
      const Material& m = kMaterials[used];
      Json material = {{"name", m.name},
                       {"pbrMetallicRoughness",
                        {{"baseColorFactor", {m.r, m.g, m.b, m.a}},
                         {"metallicFactor", 0.0},
                         {"roughnessFactor", 0.9}}}};
      if (m.a < 1.0f) material["alphaMode"] = "BLEND";
      materials.push_back(std::move(material));
    }
    if (!meshes_.empty()) {
      gltf["meshes"] = meshes_;
      gltf["materials"] = std::move(materials);
      gltf["accessors"] = accessors_;
      gltf["bufferViews"] = Json::array({Json{{"buffer", 0},
                                              {"byteOffset", 0},
                                              {"byteLength", positions_.size()},
                                              {"byteStride", 12},
                                              {"target", kArrayBuffer}},
                                         Json{{"buffer", 0},
                                              {"byteOffset", positions_.size()},
                                              {"byteLength", indices_.size()},
                                              {"target", kElementArrayBuffer}}});
      gltf["buffers"] = Json::array({Json{{"byteLength", positions_.size() + indices_.size()}}});
    }
    std::string json = gltf.dump();
    while (json.size() % 4) json.push_back(' ');
    const std::size_t binSize = meshes_.empty() ? 0 : positions_.size() + indices_.size();
    const std::size_t binPadded = (binSize + 3) / 4 * 4;
    const std::size_t total = 12 + 8 + json.size() + (binSize ? 8 + binPadded : 0);

    std::string out;
    out.reserve(total);
    appendU32(out, kGlbMagic);
    appendU32(out, 2);
    appendU32(out, std::uint32_t(total));
    appendU32(out, std::uint32_t(json.size()));
    appendU32(out, kChunkJson);
    out += json;
    if (binSize) {
      appendU32(out, std::uint32_t(binPadded));
      appendU32(out, kChunkBin);
      out += positions_;
      out += indices_;
      out.append(binPadded - binSize, '\0');
    }
    return out;
  }

 private:
  Json nodes_ = Json::array(), meshes_ = Json::array(), accessors_ = Json::array();
  std::vector<int> materials_;       // Indices into kMaterials, in order of first use.
  std::string positions_, indices_;  // Little-endian bytes.
  std::size_t vertexCount_ = 0, indexCount_ = 0;
};

/// Vertices and local indices of a subset of a triangle mesh.
void extract(const TriangleMesh& mesh, const std::vector<std::uint32_t>& triangles,
             std::vector<std::uint32_t>& remap, std::vector<Vec3f>& vertices,
             std::vector<std::uint32_t>& indices) {
  vertices.clear();
  indices.clear();
  for (std::uint32_t t : triangles) {
    for (std::uint32_t v : mesh.triangles[t]) {
      if (remap[v] == std::numeric_limits<std::uint32_t>::max()) {
        remap[v] = std::uint32_t(vertices.size());
        vertices.push_back(mesh.vertices[v]);
      }
      indices.push_back(remap[v]);
    }
  }
  for (std::uint32_t t : triangles)
    for (std::uint32_t v : mesh.triangles[t]) remap[v] = std::numeric_limits<std::uint32_t>::max();
}

}  // namespace

void writeGlb(const Model& model, const std::string& path) {
  GlbBuilder glb;
  Json root = {{"name", "Plumb model"}};
  if (!model.origin.isZero())
    root["translation"] = {model.origin.x(), model.origin.z(), 0.0 - model.origin.y()};
  const int rootNode = glb.addNode(std::move(root));

  std::vector<std::vector<std::uint32_t>> byElement(model.elements.size());
  const std::size_t triangleCount =
      std::min(model.mesh.triangles.size(), model.triangleElement.size());
  for (std::size_t t = 0; t < triangleCount; ++t)
    if (model.triangleElement[t] < byElement.size())
      byElement[model.triangleElement[t]].push_back(std::uint32_t(t));

  std::map<std::string, int> storeyNodes;
  auto parentFor = [&](const std::string& storey) {
    if (storey.empty()) return rootNode;
    auto it = storeyNodes.find(storey);
    if (it == storeyNodes.end()) {
      const int node =
          glb.addNode({{"name", "IfcBuildingStorey/" + part(storey)},
                       {"extras", {{"ifcType", "IfcBuildingStorey"}, {"name", storey}}}});
      glb.addChild(rootNode, node);
      it = storeyNodes.emplace(storey, node).first;
    }
    return it->second;
  };

  std::vector<std::uint32_t> remap(model.mesh.vertices.size(),
                                   std::numeric_limits<std::uint32_t>::max());
  std::vector<Vec3f> vertices;
  std::vector<std::uint32_t> indices;
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    if (byElement[e].empty()) continue;
    const ModelElement& element = model.elements[e];
    const std::string name =
        part(element.type) + "/" + part(element.name) + "/" + part(element.globalId);
    extract(model.mesh, byElement[e], remap, vertices, indices);
    const int mesh = glb.addMesh(name, vertices, indices, materialFor(element.type));
    const int parent = parentFor(element.storey);
    glb.addChild(parent, glb.addNode({{"name", name},
                                      {"mesh", mesh},
                                      {"extras",
                                       {{"ifcType", element.type},
                                        {"globalId", element.globalId},
                                        {"name", element.name},
                                        {"storey", element.storey}}}}));
  }
  for (const ModelSpace& space : model.spaces) {
    if (space.mesh.triangles.empty()) continue;
    const std::string name =
        "IfcSpace/" + part(space.name) + "/" + part(space.longName) + "/" + part(space.globalId);
    indices.clear();
    for (const Triangle& t : space.mesh.triangles)
      indices.insert(indices.end(), t.begin(), t.end());
    const int mesh = glb.addMesh(name, space.mesh.vertices, indices, materialFor("IfcSpace"));
    const int parent = parentFor(space.storey);
    glb.addChild(parent, glb.addNode({{"name", name},
                                      {"mesh", mesh},
                                      {"extras",
                                       {{"ifcType", "IfcSpace"},
                                        {"globalId", space.globalId},
                                        {"name", space.name},
                                        {"longName", space.longName},
                                        {"storey", space.storey}}}}));
  }
  writeFileAtomically(path, glb.glb());
}

}  // namespace plumb
