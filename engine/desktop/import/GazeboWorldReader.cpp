#include "desktop/import/GazeboWorldReader.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "desktop/import/AssimpReader.h"

namespace plumb {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The text between <tag ...> and </tag> at or after `from`; npos-safe.
bool nextElement(const std::string& xml, const std::string& tag, std::size_t& from,
                 std::string& inner, std::string& attributes) {
  const std::size_t open = xml.find("<" + tag, from);
  if (open == std::string::npos) return false;
  const std::size_t openEnd = xml.find('>', open);
  if (openEnd == std::string::npos) return false;
  const std::size_t close = xml.find("</" + tag + ">", openEnd);
  if (close == std::string::npos) return false;
  attributes = xml.substr(open + 1 + tag.size(), openEnd - open - 1 - tag.size());
  inner = xml.substr(openEnd + 1, close - openEnd - 1);
  from = close + tag.size() + 3;
  return true;
}

std::string firstElement(const std::string& xml, const std::string& tag) {
  std::size_t from = 0;
  std::string inner, attributes;
  return nextElement(xml, tag, from, inner, attributes) ? inner : std::string();
}

std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

/// SDF pose "x y z roll pitch yaw" as a 4x4 (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Matrix4d poseMatrix(const std::string& text) {
  std::istringstream in(text);
  double v[6] = {0, 0, 0, 0, 0, 0};
  for (double& x : v) in >> x;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
  m.block<3, 1>(0, 3) = Eigen::Vector3d(v[0], v[1], v[2]);
  return m;
}

struct ModelFiles {
  fs::path sdf;
  fs::path folder;  ///< Where model://NAME/... resolves to, or empty for the flat layout.
};

ModelFiles findModel(const fs::path& worldDir, const std::string& name) {
  const fs::path nested = worldDir / "models" / name / "model.sdf";
  if (fs::exists(nested)) return {nested, worldDir / "models" / name};
  const std::string prefix = "robomaker_residential_";
  std::string flat = name;
  const std::size_t at = name.find(prefix);
  if (at != std::string::npos) flat = name.substr(0, at) + name.substr(at + prefix.size());
  const fs::path flatSdf = worldDir / (flat + ".model.sdf");
  if (fs::exists(flatSdf)) return {flatSdf, {}};
  return {};
}

/// Resolves "model://NAME/meshes/file.dae" for a model found in `files`.
fs::path resolveMesh(const fs::path& worldDir, const ModelFiles& files, const std::string& uri) {
  const std::string scheme = "model://";
  std::string rest = uri.rfind(scheme, 0) == 0 ? uri.substr(scheme.size()) : uri;
  const std::size_t slash = rest.find('/');
  const std::string inModel = slash == std::string::npos ? rest : rest.substr(slash + 1);
  if (!files.folder.empty()) return files.folder / inModel;
  return worldDir / fs::path(inModel).filename();
}

}  // namespace

Model readGazeboWorld(const std::string& path, const ImportOptions& /*options*/) {
  const std::string xml = readText(path);
  if (xml.find("<sdf") == std::string::npos || xml.find("<world") == std::string::npos)
    throw Error(ErrorCode::FileUnreadable, path, "not an SDF world (no <sdf> and <world>)");
  const fs::path worldDir = fs::path(path).parent_path();

  std::vector<PlacedMeshFile> parts;
  std::vector<std::string> warnings;
  std::size_t from = 0;
  std::string inner, attributes;
  while (nextElement(xml, "model", from, inner, attributes)) {
    const std::string uri = trimmed(firstElement(firstElement(inner, "include"), "uri"));
    if (uri.rfind("model://", 0) != 0) continue;
    const std::string name = uri.substr(8);
    const ModelFiles files = findModel(worldDir, name);
    if (files.sdf.empty()) {
      warnings.push_back("model '" + name + "' not found beside the world; skipped");
      continue;
    }
    const std::string sdf = readText(files.sdf);
    const std::string visual = firstElement(sdf, "visual");
    const std::string meshUri = trimmed(firstElement(firstElement(visual, "mesh"), "uri"));
    if (meshUri.empty()) {
      warnings.push_back("model '" + name + "' has no visual mesh; skipped");
      continue;
    }
    const fs::path mesh = resolveMesh(worldDir, files, meshUri);
    if (!fs::exists(mesh)) {
      warnings.push_back("mesh '" + mesh.filename().string() + "' of model '" + name +
                         "' not found; skipped");
      continue;
    }
    Eigen::Matrix4d placement = poseMatrix(trimmed(firstElement(inner, "pose")));
    std::istringstream scaleText(trimmed(firstElement(firstElement(visual, "mesh"), "scale")));
    Eigen::Vector3d scale(1, 1, 1);
    if (scaleText >> scale.x() >> scale.y() >> scale.z())
      placement.block<3, 3>(0, 0) *= scale.asDiagonal();
    std::string modelName;
    const std::size_t q =
        attributes.find('\'') != std::string::npos ? attributes.find('\'') : attributes.find('"');
    if (q != std::string::npos)
      modelName = attributes.substr(q + 1, attributes.find_first_of("'\"", q + 1) - q - 1);
    parts.push_back({mesh.string(), placement, modelName.empty() ? name : modelName});
  }
  if (parts.empty())
    throw Error(ErrorCode::NotABuilding, path, "the world places no mesh that could be found");
  ModelBuilder builder;
  addMeshFiles(parts, builder);
  Model model = builder.build(path, "gazebo-world");
  model.warnings = std::move(warnings);
  return model;
}

}  // namespace plumb
