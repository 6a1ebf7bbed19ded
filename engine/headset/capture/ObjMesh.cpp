#include "headset/capture/ObjMesh.h"

#include <charconv>

#include "headset/capture/RecordingText.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using recording::parseDouble;
using recording::shown;

[[noreturn]] void refuse(const std::string& label, std::size_t line, const std::string& what) {
  throw Error(ErrorCode::FileUnreadable, label, "line " + std::to_string(line) + ": " + what);
}

/// The words of `line` between spaces and tabs.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
    std::size_t end = at;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
    if (end > at) out.push_back(line.substr(at, end - at));
    at = end;
  }
  return out;
}

/// The vertex of face corner `word` ("7", "7/2", "7//3", "-1"), 0-based, or -1.
long long cornerVertex(std::string_view word, std::size_t vertices) {
  const std::string_view index = word.substr(0, word.find('/'));
  long long value = 0;
  const auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), value);
  if (ec != std::errc() || end != index.data() + index.size() || value == 0) return -1;
  const long long resolved = value > 0 ? value - 1 : (long long)(vertices) + value;
  return resolved >= 0 && resolved < (long long)(vertices) ? resolved : -1;
}

}  // namespace

TriangleMesh parseObjMesh(const std::string& text, const std::string& label) {
  TriangleMesh mesh;
  std::size_t lineNumber = 0;
  std::vector<std::uint32_t> corners;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + at, end - at);
    at = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<std::string_view> w = words(line.substr(0, line.find('#')));
    if (w.empty()) continue;
    if (w[0] == "v") {
      double x = 0, y = 0, z = 0;
      if (w.size() < 4 || !parseDouble(w[1], x) || !parseDouble(w[2], y) || !parseDouble(w[3], z))
        refuse(label, lineNumber, "a vertex is \"v x y z\", not " + shown(line));
      mesh.vertices.emplace_back(float(x), float(y), float(z));
    } else if (w[0] == "f") {
      corners.clear();
      for (std::size_t k = 1; k < w.size(); ++k) {
        const long long v = cornerVertex(w[k], mesh.vertices.size());
        if (v < 0)
          refuse(label, lineNumber,
                 "face corner " + shown(w[k]) + " names no vertex of the " +
                     std::to_string(mesh.vertices.size()) + " before it");
        corners.push_back(std::uint32_t(v));
      }
      if (corners.size() < 3) refuse(label, lineNumber, "a face has at least 3 corners");
      addPolygon(mesh, corners);
    }
  }
  if (mesh.triangles.empty()) throw Error(ErrorCode::FileUnreadable, label, "holds no faces");
  return mesh;
}

TriangleMesh readObjMesh(const std::string& path) {
  return parseObjMesh(recording::readWholeFile(path), path);
}

}  // namespace plumb
