#include "desktop/import/AssimpReader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <filesystem>
#include <map>

namespace plumb {
namespace {

constexpr unsigned kReadFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                aiProcess_SortByPType | aiProcess_ValidateDataStructure;

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

/// Rotation taking a Y-up frame to Plumb's Z-up frame: (x, y, z) -> (x, -z, y).
Eigen::Matrix4d zUpFromYUp() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return m;
}

/// Metadata parsed from node names written as Plumb's GLB writer and IFC tools do:
/// "IfcType/Name/GlobalId", "IfcSpace/Name/LongName/GlobalId", "IfcBuildingStorey/Name".
struct NodeLabel {
  std::string type, name, longName, globalId;
};

std::vector<std::string> splitSlash(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t slash = s.find('/', start);
    parts.push_back(s.substr(start, slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return parts;
}

bool looksLikeGlobalId(const std::string& s) {
  if (s.size() != 22) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '$') return false;
  }
  return true;
}

NodeLabel parseNodeName(const std::string& name) {
  NodeLabel label;
  const std::vector<std::string> parts = splitSlash(name);
  const bool ifcType = parts.size() >= 2 && parts[0].rfind("Ifc", 0) == 0;
  if (ifcType && parts.size() == 4 && parts[0] == "IfcSpace" && looksLikeGlobalId(parts[3])) {
    label = {parts[0], parts[1], parts[2], parts[3]};
  } else if (ifcType && parts.size() == 3 && looksLikeGlobalId(parts[2])) {
    label = {parts[0], parts[1], {}, parts[2]};
  } else if (ifcType && parts.size() == 2) {
    label = {parts[0], parts[1], {}, {}};
  } else {
    label.name = name;
  }
  return label;
}

class SceneWalker {
 public:
  SceneWalker(const aiScene& scene, ModelBuilder& builder, std::string fileTag)
      : scene_(scene), builder_(builder), fileTag_(std::move(fileTag)) {}

  void walk(const aiNode& node, const Eigen::Matrix4d& parentToBim, const std::string& storey,
            const std::string& nameOverride) {
    const Eigen::Matrix4d toBim = parentToBim * toEigen(node.mTransformation);
    const std::string nodeName = node.mName.C_Str();
    NodeLabel label = parseNodeName(nodeName);
    std::string childStorey = storey;
    if (label.type == "IfcBuildingStorey") childStorey = label.name;
    if (node.mNumMeshes > 0) addNode(node, toBim, label, storey, nameOverride);
    for (unsigned i = 0; i < node.mNumChildren; ++i)
      walk(*node.mChildren[i], toBim, childStorey, nameOverride);
  }

 private:
  void addNode(const aiNode& node, const Eigen::Matrix4d& toBim, const NodeLabel& label,
               const std::string& storey, const std::string& nameOverride) {
    std::vector<Vec3d> vertices;
    std::vector<std::uint32_t> indices;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[m]];
      if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
      const auto base = std::uint32_t(vertices.size());
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& p = mesh.mVertices[v];
        vertices.push_back((toBim * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>());
      }
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;
        for (int k = 0; k < 3; ++k) indices.push_back(base + face.mIndices[k]);
      }
    }
    if (indices.empty()) return;
    // A mirroring placement flips the winding; undo it so fronts stay fronts.
    if (toBim.block<3, 3>(0, 0).determinant() < 0) {
      for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
        std::swap(indices[t + 1], indices[t + 2]);
    }
    const std::string pathKey =
        fileTag_ + "#" + std::to_string(counter_++) + "#" + node.mName.C_Str();
    const std::string globalId =
        label.globalId.empty() ? syntheticGlobalId(pathKey) : label.globalId;
    if (label.type == "IfcSpace") {
      ModelSpace space;
      space.globalId = globalId;
      space.name = label.name;
      space.longName = label.longName;
      space.storey = storey;
      builder_.addSpace(std::move(space), vertices, indices);
      return;
    }
    ModelElement element;
    element.globalId = globalId;
    element.type = label.type;
    element.name = nameOverride.empty() ? label.name : nameOverride;
    element.storey = storey;
    builder_.addTriangles(builder_.addElement(std::move(element)), vertices, indices);
  }

  const aiScene& scene_;
  ModelBuilder& builder_;
  std::string fileTag_;
  std::size_t counter_ = 0;
};

const aiScene* readScene(Assimp::Importer& importer, const std::string& path, bool keepNativeAxes) {
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, keepNativeAxes);
  importer.SetPropertyBool(AI_CONFIG_FBX_CONVERT_TO_M, true);
  const aiScene* scene = importer.ReadFile(path, kReadFlags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "the file could not be parsed";
    throw Error(ErrorCode::FileUnreadable, path, reason);
  }
  return scene;
}

/// The rotation from the file's axes to Z up.
Eigen::Matrix4d axesToBim(const aiScene& scene, const std::string& ext, UpAxis requested) {
  if (requested == UpAxis::Y) return zUpFromYUp();
  if (requested == UpAxis::Z) return Eigen::Matrix4d::Identity();
  if (ext == ".gltf" || ext == ".glb" || ext == ".dae") return zUpFromYUp();  // assimp gives Y up
  if (ext == ".fbx") {
    int upAxis = 1;
    if (scene.mMetaData != nullptr) scene.mMetaData->Get("UpAxis", upAxis);
    return upAxis == 2 ? Eigen::Matrix4d::Identity() : zUpFromYUp();
  }
  return Eigen::Matrix4d::Identity();
}

}  // namespace

bool isAssimpFormat(const std::string& ext) {
  static const char* kExtensions[] = {".fbx", ".obj", ".gltf", ".glb", ".dae", ".ply", ".stl"};
  for (const char* e : kExtensions) {
    if (ext == e) return true;
  }
  return false;
}

Model readWithAssimp(const std::string& path, const std::string& ext,
                     const ImportOptions& options) {
  Assimp::Importer importer;
  const aiScene* scene = readScene(importer, path, /*keepNativeAxes=*/false);
  ModelBuilder builder;
  SceneWalker walker(*scene, builder, std::filesystem::path(path).filename().string());
  walker.walk(*scene->mRootNode, axesToBim(*scene, ext, options.upAxis), {}, {});
  std::string format = ext.substr(1);
  if (format == "glb") format = "gltf";
  return builder.build(path, format);
}

void addMeshFiles(const std::vector<PlacedMeshFile>& parts, ModelBuilder& builder) {
  std::map<std::string, int> uses;
  for (const PlacedMeshFile& part : parts) {
    Assimp::Importer importer;
    const aiScene* scene = readScene(importer, part.path, /*keepNativeAxes=*/true);
    SceneWalker walker(*scene, builder, part.elementName + "#" + std::to_string(uses[part.path]++));
    walker.walk(*scene->mRootNode, part.bimFromFile, {}, part.elementName);
  }
}

}  // namespace plumb
