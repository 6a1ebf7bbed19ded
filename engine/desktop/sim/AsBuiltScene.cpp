#include "desktop/sim/AsBuiltScene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "desktop/raycast/RayScene.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

Vec3f clutterSize(const ClutterRequest& c, const std::string& path) {
  if (c.kind == "person") return {0.5f, 0.3f, 1.75f};
  if (c.kind == "pallet") return {1.2f, 0.8f, 0.9f};  // a loaded euro pallet
  if (c.kind == "machine") return {2.0f, 1.2f, 1.8f};
  if (c.kind == "box") {
    if ((c.sizeM.array() <= 0).any())
      throw Error(ErrorCode::InvalidArgument, path, "a clutter box needs a positive sizeM");
    return c.sizeM;
  }
  throw Error(ErrorCode::InvalidArgument, path,
              "unknown clutter kind '" + c.kind + "' (person, pallet, machine or box)");
}

Vec3f vec3(const nlohmann::json& j, const std::string& path, const char* what) {
  if (!j.is_array() || j.size() != 3)
    throw Error(ErrorCode::FileUnreadable, path, std::string(what) + " must be [x, y, z]");
  return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

/// Appends an axis-aligned (in its own yaw) closed box with outward faces.
void addBox(TriangleMesh& mesh, std::vector<std::int32_t>& owner, const PlacedClutter& c) {
  const auto base = std::uint32_t(mesh.vertices.size());
  const float cs = std::cos(c.yawRad), sn = std::sin(c.yawRad);
  for (int k = 0; k < 8; ++k) {
    const float x = ((k & 1) ? 0.5f : -0.5f) * c.sizeM.x();
    const float y = ((k & 2) ? 0.5f : -0.5f) * c.sizeM.y();
    const float z = (k & 4) ? c.sizeM.z() : 0.0f;
    mesh.vertices.emplace_back(c.centreM + Vec3f(cs * x - sn * y, sn * x + cs * y, z));
  }
  static const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                   {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                   {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({base + f[0], base + f[1], base + f[2]});
    owner.push_back(-1);
  }
}

}  // namespace

DeviationSpec readDeviationSpec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::FileNotFound, path, "cannot open the deviation spec");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw Error(ErrorCode::FileUnreadable, path, std::string("not valid JSON: ") + e.what());
  }
  DeviationSpec spec;
  try {
    for (const auto& c : j.value("clutter", nlohmann::json::array())) {
      ClutterRequest r;
      r.kind = c.at("kind").get<std::string>();
      r.count = c.value("count", 1);
      if (c.contains("sizeM")) r.sizeM = vec3(c["sizeM"], path, "sizeM");
      clutterSize(r, path);
      if (r.count < 0 || r.count > 1000)
        throw Error(ErrorCode::InvalidArgument, path, "clutter count must be 0..1000");
      spec.clutter.push_back(r);
    }
    for (const auto& id : j.value("remove", nlohmann::json::array()))
      spec.remove.push_back(id.get<std::string>());
    for (const auto& m : j.value("move", nlohmann::json::array()))
      spec.move.push_back(
          {m.at("globalId").get<std::string>(), vec3(m.at("offsetM"), path, "offsetM")});
    spec.seed = j.value("seed", std::uint64_t(1));
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(ErrorCode::FileUnreadable, path, std::string("bad deviation spec: ") + e.what());
  }
  return spec;
}

AsBuiltScene buildAsBuiltScene(const Model& model, const DeviationSpec& spec,
                               const std::vector<Vec3f>& floorProbes, const Vec3f& standing) {
  return buildAsBuiltScene(model, spec, floorProbes, std::vector<Vec3f>{standing}, 1.0f);
}

AsBuiltScene buildAsBuiltScene(const Model& model, const DeviationSpec& spec,
                               const std::vector<Vec3f>& floorProbes,
                               const std::vector<Vec3f>& keepClear, float clearM) {
  std::map<std::string, std::uint32_t> byId;
  for (std::uint32_t e = 0; e < model.elements.size(); ++e)
    byId.emplace(model.elements[e].globalId, e);
  std::vector<bool> removed(model.elements.size(), false);
  std::vector<Vec3f> offset(model.elements.size(), Vec3f::Zero());
  AsBuiltScene out;
  for (const std::string& id : spec.remove) {
    const auto it = byId.find(id);
    if (it == byId.end())
      throw Error(ErrorCode::InvalidArgument, {}, "deviation: no element with GlobalId " + id);
    removed[it->second] = true;
    out.summary.removed.push_back(id);
  }
  for (const ElementMove& m : spec.move) {
    const auto it = byId.find(m.globalId);
    if (it == byId.end())
      throw Error(ErrorCode::InvalidArgument, {},
                  "deviation: no element with GlobalId " + m.globalId);
    offset[it->second] += m.offsetM;
    out.summary.moved.push_back(m);
  }
  // Elements keep their triangles unless removed; moved ones get their own shifted vertices.
  for (std::size_t t = 0; t < model.mesh.triangles.size(); ++t) {
    const std::uint32_t e = model.triangleElement[t];
    if (removed[e]) continue;
    const auto base = std::uint32_t(out.mesh.vertices.size());
    for (int k = 0; k < 3; ++k)
      out.mesh.vertices.emplace_back(model.mesh.vertices[model.mesh.triangles[t][k]] + offset[e]);
    out.mesh.triangles.push_back({base, base + 1, base + 2});
    out.triangleElement.push_back(std::int32_t(e));
  }
  // Clutter on the floor below random probes of the room.
  std::vector<Vec3f> spots;
  for (const Vec3f& p : floorProbes) {
    const bool clear = std::none_of(keepClear.begin(), keepClear.end(), [&](const Vec3f& k) {
      return std::hypot(p.x() - k.x(), p.y() - k.y()) <= clearM;
    });
    if (clear) spots.push_back(p);
  }
  if (!spec.clutter.empty() && !spots.empty()) {
    const RayScene scene(model.mesh);
    std::mt19937_64 rng(spec.seed);
    std::uniform_real_distribution<float> yaw(-3.14159f, 3.14159f);
    for (const ClutterRequest& request : spec.clutter) {
      for (int k = 0; k < request.count; ++k) {
        const Vec3f& spot =
            spots[std::uniform_int_distribution<std::size_t>(0, spots.size() - 1)(rng)];
        const RayHit floor = scene.intersect(spot, -Vec3f::UnitZ());
        if (!floor.hit()) continue;
        PlacedClutter c;
        c.kind = request.kind;
        c.sizeM = clutterSize(request, {});
        c.centreM = spot - Vec3f(0, 0, floor.distance);
        c.yawRad = yaw(rng);
        addBox(out.mesh, out.triangleElement, c);
        out.summary.clutter.push_back(c);
      }
    }
  }
  return out;
}

}  // namespace plumb
