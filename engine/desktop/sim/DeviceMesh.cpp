#include "desktop/sim/DeviceMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <unordered_map>

#include "headset/capture/RecordingText.h"
#include "headset/common/AtomicFile.h"

namespace plumb {
namespace {

using Cell = std::array<int, 3>;

constexpr std::int64_t kBias = 1 << 20;

std::uint64_t keyOf(const Cell& c) {
  const auto part = [](int v) { return std::uint64_t(std::int64_t(v) + kBias) & 0x1FFFFF; };
  return (part(c[0]) << 42) | (part(c[1]) << 21) | part(c[2]);
}

struct Voxel {
  float sdf = 0;
  float weight = 0;
};

/// A truncated signed distance field: positive in front of the surface (towards the sensor).
class DistanceField {
 public:
  explicit DistanceField(const DeviceMeshOptions& o) : o_(o) {}

  void integrate(const DepthFrame& frame, const std::vector<Eigen::Vector3f>& lut,
                 const Eigen::Matrix4d& rig2cam) {
    const Eigen::Matrix4d cam2world = frame.rig2world * rig2cam.inverse();
    const Eigen::Matrix3f rotation = cam2world.topLeftCorner<3, 3>().cast<float>();
    const Vec3f sensor = cam2world.topRightCorner<3, 1>().cast<float>();
    const int stride = std::max(1, o_.pixelStride);
    for (int y = 0; y < kLongThrowHeight; y += stride) {
      for (int x = 0; x < kLongThrowWidth; x += stride) {
        const std::size_t i = std::size_t(y) * kLongThrowWidth + std::size_t(x);
        const float range = float(frame.depthMm[i]) * 0.001f;
        if (range <= 0.25f || range > o_.maxRangeM) continue;
        integrateRay(sensor, (rotation * lut[i]).normalized(), range);
      }
    }
  }

  const Voxel* at(const Cell& c) const {
    const auto it = voxels_.find(keyOf(c));
    return it == voxels_.end() || it->second.weight <= 0 ? nullptr : &it->second;
  }
  std::vector<Cell> cells() const {
    std::vector<Cell> out;
    out.reserve(voxels_.size());
    for (const auto& entry : voxels_) {
      if (entry.second.weight <= 0) continue;
      const std::uint64_t key = entry.first;
      const auto part = [key](int shift) {
        return int(std::int64_t((key >> shift) & 0x1FFFFF) - kBias);
      };
      out.push_back({part(42), part(21), part(0)});
    }
    std::sort(out.begin(), out.end());  // the same mesh on every run
    return out;
  }
  Vec3f centre(const Cell& c) const {
    return Vec3f(float(c[0]) + 0.5f, float(c[1]) + 0.5f, float(c[2]) + 0.5f) * o_.voxelM;
  }

 private:
  void integrateRay(const Vec3f& sensor, const Vec3f& direction, float range) {
    const float step = 0.5f * o_.voxelM;
    for (float t = range - o_.truncationM; t <= range + o_.truncationM; t += step) {
      if (t <= 0) continue;
      const Vec3f p = sensor + t * direction;
      const Cell c{int(std::floor(p.x() / o_.voxelM)), int(std::floor(p.y() / o_.voxelM)),
                   int(std::floor(p.z() / o_.voxelM))};
      // The projective distance of the voxel's centre along the ray, truncated.
      const float along = (centre(c) - sensor).dot(direction);
      const float sdf = std::clamp((range - along) / o_.truncationM, -1.0f, 1.0f);
      Voxel& v = voxels_[keyOf(c)];
      v.sdf = (v.sdf * v.weight + sdf) / (v.weight + 1);
      v.weight += 1;
    }
  }

  DeviceMeshOptions o_;
  std::unordered_map<std::uint64_t, Voxel> voxels_;
};

/// The zero surface of a field by marching tetrahedra: six tetrahedra about each cube's
/// diagonal, vertices shared along the grid's edges.
class SurfaceExtraction {
 public:
  explicit SurfaceExtraction(const DistanceField& field) : field_(field) {}

  TriangleMesh run() {
    static constexpr int kTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                              {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
    for (const Cell& origin : field_.cells()) {
      std::array<Cell, 8> corner;
      std::array<float, 8> value{};
      bool complete = true;
      for (int k = 0; k < 8 && complete; ++k) {
        corner[std::size_t(k)] = {origin[0] + (k & 1), origin[1] + ((k >> 1) & 1),
                                  origin[2] + ((k >> 2) & 1)};
        const Voxel* v = field_.at(corner[std::size_t(k)]);
        complete = v != nullptr;
        if (v != nullptr) value[std::size_t(k)] = v->sdf;
      }
      if (!complete) continue;
      for (const auto& t : kTetrahedra) {
        const std::array<int, 4> ids{t[0], t[1], t[2], t[3]};
        tetrahedron(corner, value, ids);
      }
    }
    return std::move(mesh_);
  }

 private:
  std::uint32_t vertexOn(const Cell& a, float va, const Cell& b, float vb) {
    const std::uint64_t ka = keyOf(a), kb = keyOf(b);
    const auto edge = std::minmax(ka, kb);
    const auto found = edges_.find({edge.first, edge.second});
    if (found != edges_.end()) return found->second;
    const float t = va / (va - vb);
    const Vec3f p = field_.centre(a) + t * (field_.centre(b) - field_.centre(a));
    const auto index = std::uint32_t(mesh_.vertices.size());
    mesh_.vertices.push_back(p);
    edges_.emplace(std::make_pair(edge.first, edge.second), index);
    return index;
  }

  /// Adds the triangle, wound so that its normal points along `towardFront`.
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vec3f& towardFront) {
    const auto& v = mesh_.vertices;
    const Vec3f n = (v[b] - v[a]).cross(v[c] - v[a]);
    if (n.dot(towardFront) >= 0)
      mesh_.triangles.push_back({a, b, c});
    else
      mesh_.triangles.push_back({a, c, b});
  }

  void tetrahedron(const std::array<Cell, 8>& corner, const std::array<float, 8>& value,
                   const std::array<int, 4>& ids) {
    std::vector<int> behind, front;
    Vec3f behindSum = Vec3f::Zero(), frontSum = Vec3f::Zero();
    for (int id : ids) {
      const bool isBehind = value[std::size_t(id)] < 0;
      (isBehind ? behind : front).push_back(id);
      (isBehind ? behindSum : frontSum) += field_.centre(corner[std::size_t(id)]);
    }
    if (behind.empty() || front.empty()) return;
    // From the corners behind the surface to those in front: the way the surface faces.
    const Vec3f towardFront = frontSum / float(front.size()) - behindSum / float(behind.size());
    const auto on = [&](int a, int b) {
      return vertexOn(corner[std::size_t(a)], value[std::size_t(a)], corner[std::size_t(b)],
                      value[std::size_t(b)]);
    };
    if (behind.size() == 1 || front.size() == 1) {
      const bool loneBehind = behind.size() == 1;
      const int lone = loneBehind ? behind[0] : front[0];
      const std::vector<int>& others = loneBehind ? front : behind;
      triangle(on(lone, others[0]), on(lone, others[1]), on(lone, others[2]), towardFront);
      return;
    }
    // Two either side: a quad across the four edges between them, as two triangles.
    const std::uint32_t q0 = on(behind[0], front[0]), q1 = on(behind[0], front[1]);
    const std::uint32_t q2 = on(behind[1], front[1]), q3 = on(behind[1], front[0]);
    triangle(q0, q1, q2, towardFront);
    triangle(q0, q2, q3, towardFront);
  }

  const DistanceField& field_;
  TriangleMesh mesh_;
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::uint32_t> edges_;
};

void smooth(TriangleMesh& mesh, int passes) {
  std::vector<std::vector<std::uint32_t>> neighbours(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      neighbours[t[std::size_t(k)]].push_back(t[std::size_t((k + 1) % 3)]);
      neighbours[t[std::size_t((k + 1) % 3)]].push_back(t[std::size_t(k)]);
    }
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<Vec3f> moved = mesh.vertices;
    for (std::size_t v = 0; v < moved.size(); ++v) {
      if (neighbours[v].empty()) continue;
      Vec3f mean = Vec3f::Zero();
      for (std::uint32_t n : neighbours[v]) mean += mesh.vertices[n];
      mean /= float(neighbours[v].size());
      moved[v] = mesh.vertices[v] + 0.5f * (mean - mesh.vertices[v]);
    }
    mesh.vertices = std::move(moved);
  }
}

void punchHoles(TriangleMesh& mesh, const DeviceMeshOptions& o) {
  double area = 0;
  const auto& v = mesh.vertices;
  for (const auto& t : mesh.triangles)
    area += 0.5 * double((v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm());
  const auto holes =
      std::size_t(o.holeShare * area / (M_PI * double(o.holeRadiusM) * o.holeRadiusM));
  if (holes == 0 || mesh.triangles.empty()) return;
  std::mt19937_64 random(o.seed);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.triangles.size() - 1);
  std::vector<Vec3f> centres;
  centres.reserve(holes);
  for (std::size_t h = 0; h < holes; ++h) centres.push_back(v[mesh.triangles[pick(random)][0]]);
  const float r2 = o.holeRadiusM * o.holeRadiusM;
  const auto inHole = [&](const std::array<std::uint32_t, 3>& t) {
    const Vec3f c = (v[t[0]] + v[t[1]] + v[t[2]]) / 3.0f;
    return std::any_of(centres.begin(), centres.end(),
                       [&](const Vec3f& h) { return (c - h).squaredNorm() < r2; });
  };
  mesh.triangles.erase(std::remove_if(mesh.triangles.begin(), mesh.triangles.end(), inHole),
                       mesh.triangles.end());
}

void appendBytes(std::string& out, const void* data, std::size_t size) {
  out.append(static_cast<const char*>(data), size);
}

}  // namespace

TriangleMesh deviceMeshOf(const Recording& recording, const DeviceMeshOptions& options) {
  DistanceField field(options);
  if (recording.frames.empty()) return {};
  const std::uint64_t last = recording.frames.back().timestamp;
  const auto lag = std::uint64_t(options.lagS * 1e7);
  for (const DepthFrame& frame : recording.frames)
    if (frame.timestamp + lag <= last || recording.frames.size() == 1)
      field.integrate(frame, recording.lut, recording.rig2cam);
  TriangleMesh mesh = SurfaceExtraction(field).run();
  smooth(mesh, options.smoothingPasses);
  punchHoles(mesh, options);
  return mesh;
}

std::vector<SensorSample> sensorPathOf(const Recording& recording) {
  std::vector<SensorSample> out;
  out.reserve(recording.frames.size());
  for (const DepthFrame& f : recording.frames)
    out.push_back({f.timestamp, f.rig2world.topRightCorner<3, 1>()});
  return out;
}

void writeMeshCapture(const std::string& folder, const TriangleMesh& mesh,
                      const std::vector<SensorSample>& path) {
  std::string ply = "ply\nformat binary_little_endian 1.0\ncomment plumb simulated device mesh\n";
  ply += "element vertex " + std::to_string(mesh.vertices.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  ply += "element face " + std::to_string(mesh.triangles.size()) +
         "\nproperty list uchar uint vertex_indices\nend_header\n";
  for (const Vec3f& p : mesh.vertices) appendBytes(ply, p.data(), 3 * sizeof(float));
  for (const auto& t : mesh.triangles) {
    const std::uint8_t three = 3;
    appendBytes(ply, &three, 1);
    appendBytes(ply, t.data(), 3 * sizeof(std::uint32_t));
  }
  writeFileAtomically(recording::joinPath(folder, kMeshPlyName), ply);
  std::string text;
  for (const SensorSample& s : path) {
    text += std::to_string(s.timestamp);
    for (int k = 0; k < 3; ++k) {
      text += ',';
      recording::appendNumber(text, s.position[k]);
    }
    text += '\n';
  }
  writeFileAtomically(recording::joinPath(folder, kMeshPathName), text);
}

}  // namespace plumb
