#include "desktop/import/ModelImporter.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "desktop/import/AssimpReader.h"
#include "desktop/import/GazeboWorldReader.h"
#include "desktop/import/IfcReader.h"
#include "headset/common/Sha256.h"
#include "headset/session/SessionManifest.h"

namespace plumb {

std::string fileSha256(const std::string& path) {
  return sha256OfFile(path);
}

std::string syntheticGlobalId(const std::string& seedText) {
  static const char* kAlphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";
  const Sha256::Digest d = Sha256::of(seedText.data(), seedText.size());
  // 128 bits as IFC does: 2 bits in the first character, then 21 characters of 6 bits.
  std::string id;
  id.push_back(kAlphabet[d[0] & 3]);
  unsigned bitBuffer = 0;
  int bits = 0;
  std::size_t byte = 1;
  while (id.size() < 22) {
    if (bits < 6) {
      bitBuffer = (bitBuffer << 8) | d[byte++];
      bits += 8;
    }
    id.push_back(kAlphabet[(bitBuffer >> (bits - 6)) & 63]);
    bits -= 6;
  }
  return id;
}

Model importModel(const std::string& path, const ImportOptions& options, const Progress& progress) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(ErrorCode::FileNotFound, path, "no such file");
  if (fs::is_directory(path, ec)) throw Error(ErrorCode::UnsupportedFormat, path, "is a folder");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });

  progress.update("reading model", 0.0);
  Model model;
  if (ext == ".ifc") {
    model = readIfc(path, progress);
  } else if (ext == ".world" || ext == ".sdf") {
    model = readGazeboWorld(path, options);
  } else if (isAssimpFormat(ext)) {
    model = readWithAssimp(path, ext, options);
  } else {
    throw Error(ErrorCode::UnsupportedFormat, path,
                "unsupported model format '" + ext +
                    "' (Plumb reads .ifc, .fbx, .obj, .gltf, .glb, .dae, .ply, .stl, .world)");
  }
  model.sha256 = fileSha256(path);
  if (model.mesh.triangles.empty())
    throw Error(ErrorCode::NotABuilding, path, "the model contains no surface geometry");
  progress.update("reading model", 1.0);
  return model;
}

}  // namespace plumb
