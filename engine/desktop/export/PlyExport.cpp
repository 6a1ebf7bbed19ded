#include "desktop/export/PlyExport.h"

#include <cstring>
#include <filesystem>

#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

std::string safeFileName(std::string name) {
  for (char& c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  }
  return name;
}

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

std::vector<std::string> exportPackPly(const Pack& pack, const std::string& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error(ErrorCode::WriteFailed, folder, ec.message());
  const bool wide = pack.origin.cwiseAbs().maxCoeff() > 1000.0;
  const char* coordinate = wide ? "double" : "float";
  std::vector<std::string> paths;
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    const PackWorkspace& ws = pack.workspaces[w];
    for (int l = 0; l < kPackLevelCount; ++l) {
      const PackLevel& level = ws.levels[std::size_t(l)];
      char prefix[32];
      std::snprintf(prefix, sizeof prefix, "ws%03zu", w);
      const std::string path =
          (std::filesystem::path(folder) / (std::string(prefix) + "_" + safeFileName(ws.name) +
                                            "_" + packLevelName(PackLevelId(l)) + ".ply"))
              .string();
      std::string out = "ply\nformat binary_little_endian 1.0\ncomment Plumb pack " +
                        pack.sourceName + ", workspace \"" + ws.name + "\", level " +
                        packLevelName(PackLevelId(l)) + ", BIM frame, metres\n";
      out += "element vertex " + std::to_string(level.points.size()) + "\n";
      for (const char* axis : {"x", "y", "z"})
        out += std::string("property ") + coordinate + " " + axis + "\n";
      out +=
          "property float nx\nproperty float ny\nproperty float nz\nproperty uint "
          "element\nend_header\n";
      for (std::size_t i = 0; i < level.points.size(); ++i) {
        const Vec3d p = pack.origin + level.points[i].cast<double>();
        for (int k = 0; k < 3; ++k) {
          if (wide)
            put(out, p[k]);
          else
            put(out, float(p[k]));
        }
        for (int k = 0; k < 3; ++k) put(out, level.normals[i][k]);
        put(out, std::uint32_t(level.elements[i]));
      }
      writeFileAtomically(path, out);
      paths.push_back(path);
    }
  }
  return paths;
}

void exportDeviationPly(const std::string& path, const std::vector<Vec3f>& points,
                        const std::vector<float>& deviations,
                        const std::vector<std::uint32_t>& elements, const Vec3d& origin,
                        const std::string& comment) {
  if (deviations.size() != points.size() || elements.size() != points.size())
    throw Error(ErrorCode::InvalidArgument, path, "one deviation and element per point needed");
  const bool wide = origin.cwiseAbs().maxCoeff() > 1000.0;
  const char* coordinate = wide ? "double" : "float";
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment " + comment +
                    "\ncomment BIM frame, metres; deviation: signed distance to the nearest "
                    "model surface, positive in front of it\n";
  out += "element vertex " + std::to_string(points.size()) + "\n";
  for (const char* axis : {"x", "y", "z"})
    out += std::string("property ") + coordinate + " " + axis + "\n";
  // `deviation` is the documented property; `scalar_deviation` repeats it under the name
  // CloudCompare's command line loads as a scalar field without asking.
  out +=
      "property float deviation\nproperty float scalar_deviation\nproperty uint "
      "element\nend_header\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3d p = origin + points[i].cast<double>();
    for (int k = 0; k < 3; ++k) {
      if (wide)
        put(out, p[k]);
      else
        put(out, float(p[k]));
    }
    put(out, deviations[i]);
    put(out, deviations[i]);
    put(out, elements[i]);
  }
  writeFileAtomically(path, out);
}

}  // namespace plumb
