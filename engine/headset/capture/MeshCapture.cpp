#include "headset/capture/MeshCapture.h"

#include <cmath>
#include <fstream>

#include "headset/capture/ObjMesh.h"
#include "headset/capture/PlyMesh.h"
#include "headset/capture/RecordingText.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

bool fileExists(const std::string& path) {
  return std::ifstream(path).good();
}

/// A small, fast, seedable generator: the samples are the same on every run and CPU.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

/// The path thinned to positions at least `step` apart along it.
std::vector<Vec3f> thinnedPath(const std::vector<SensorSample>& path, float step) {
  std::vector<Vec3f> out;
  for (const SensorSample& s : path) {
    const Vec3f p = s.position.cast<float>();
    if (out.empty() || (p - out.back()).norm() >= step) out.push_back(p);
  }
  return out;
}

std::size_t nearestOf(const std::vector<Vec3f>& path, const Vec3f& p) {
  std::size_t best = 0;
  float bestDistance = std::numeric_limits<float>::max();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const float d = (path[k] - p).squaredNorm();
    if (d < bestDistance) {
      bestDistance = d;
      best = k;
    }
  }
  return best;
}

struct Views {
  std::vector<std::vector<Vec3f>> points, viewpoints;  ///< One view per path position.
};

void sampleTriangle(const Vec3f& a, const Vec3f& b, const Vec3f& c, std::size_t count,
                    SplitMix& random, const std::vector<Vec3f>& path, const MeshSampling& s,
                    Views& views) {
  const Vec3f normal = (b - a).cross(c - a).normalized();
  for (std::size_t k = 0; k < count; ++k) {
    // Uniform on the triangle: the square root folds the unit square onto it.
    const double r1 = std::sqrt(random.uniform()), r2 = random.uniform();
    const Vec3f p = float(1 - r1) * a + float(r1 * (1 - r2)) * b + float(r1 * r2) * c;
    const std::size_t view = path.empty() ? 0 : nearestOf(path, p);
    views.points[view].push_back(p);
    views.viewpoints[view].push_back(path.empty() ? Vec3f(p + s.viewDistanceM * normal)
                                                  : path[view]);
  }
}

}  // namespace

std::string meshCaptureFile(const std::string& folder) {
  for (const char* name : {kMeshPlyName, kMeshObjName}) {
    std::string path = recording::joinPath(folder, name);
    if (fileExists(path)) return path;
  }
  return {};
}

std::vector<SensorSample> parseSensorPath(const std::string& text, const std::string& label) {
  std::vector<SensorSample> out;
  std::size_t line = 0;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::vector<std::string_view> t =
        recording::tokens(std::string_view(text).substr(at, end - at));
    at = end + 1;
    ++line;
    if (t.empty() || t[0].front() == '#') continue;
    SensorSample s;
    double x = 0, y = 0, z = 0;
    if (t.size() != 4 || !recording::parseUint64(t[0], s.timestamp) ||
        !recording::parseDouble(t[1], x) || !recording::parseDouble(t[2], y) ||
        !recording::parseDouble(t[3], z))
      throw Error(ErrorCode::FileUnreadable, label,
                  "line " + std::to_string(line) + ": expected \"timestamp,x,y,z\"");
    s.position = Vec3d(x, y, z);
    out.push_back(s);
  }
  return out;
}

MeshCapture readMeshCapture(const std::string& folder) {
  const std::string meshFile = meshCaptureFile(folder);
  if (meshFile.empty())
    throw Error(ErrorCode::FileNotFound, folder,
                std::string("holds neither a depth recording nor a mesh (") + kMeshPlyName +
                    " or " + kMeshObjName + ")");
  MeshCapture out;
  const bool ply = meshFile.size() >= 4 && meshFile.compare(meshFile.size() - 4, 4, ".ply") == 0;
  out.mesh = ply ? readPlyMesh(meshFile) : readObjMesh(meshFile);
  const std::string pathFile = recording::joinPath(folder, kMeshPathName);
  if (fileExists(pathFile))
    out.path = parseSensorPath(recording::readWholeFile(pathFile), pathFile);
  return out;
}

void addMeshCapture(const MeshCapture& capture, ScanFusion& fused, const MeshSampling& sampling) {
  const std::vector<Vec3f> path = thinnedPath(capture.path, sampling.pathStepM);
  Views views;
  views.points.resize(std::max<std::size_t>(1, path.size()));
  views.viewpoints.resize(views.points.size());
  SplitMix random(sampling.seed);
  const double perArea = 1.0 / (double(sampling.spacingM) * sampling.spacingM);
  const auto& v = capture.mesh.vertices;
  for (const auto& t : capture.mesh.triangles) {
    if (t[0] >= v.size() || t[1] >= v.size() || t[2] >= v.size())
      throw Error(ErrorCode::InvalidArgument, "",
                  "a triangle names a vertex beyond the mesh's " + std::to_string(v.size()));
    const Vec3f &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
    const double area = 0.5 * double((b - a).cross(c - a).norm());
    if (!(area > 0)) continue;  // degenerate, or not finite
    // As many samples as the area holds, the fraction drawn: small triangles are not lost.
    const double expected = area * perArea;
    const auto count = std::size_t(expected + random.uniform());
    sampleTriangle(a, b, c, count, random, path, sampling, views);
  }
  for (std::size_t k = 0; k < views.points.size(); ++k)
    fused.addPoints(views.points[k].data(), views.viewpoints[k].data(), views.points[k].size());
}

FusedScan fuseMeshCapture(const MeshCapture& capture, const FusionOptions& fusion,
                          const MeshSampling& sampling) {
  ScanFusion fused(fusion);
  addMeshCapture(capture, fused, sampling);
  return fused.result();
}

}  // namespace plumb
