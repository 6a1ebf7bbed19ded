#include "desktop/synth/TruthWriter.h"

#include <cmath>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "headset/common/AtomicFile.h"

namespace plumb {
namespace {

using Json = nlohmann::ordered_json;

double tenthMm(double v) {
  return std::round(v * 1e4) / 1e4;
}

Json point(const Vec3d& v) {
  return Json::array({tenthMm(v.x()), tenthMm(v.y()), tenthMm(v.z())});
}

}  // namespace

void writeTruthJson(const SynthBuilding& building, const std::string& path) {
  const Model& model = building.model;
  Json truth;
  truth["generator"] = {{"kind", synthKindName(building.options.kind)},
                        {"rooms", building.options.rooms},
                        {"seed", building.options.seed},
                        {"hiddenElements", building.options.hiddenElements}};
  Json rooms = Json::array();
  for (const TruthRoom& room : building.rooms) {
    Json footprint = Json::array();
    for (const Eigen::Vector2d& p : room.footprint)
      footprint.push_back(Json::array({p.x(), p.y()}));
    rooms.push_back({{"id", room.id},
                     {"name", room.name},
                     {"footprint", std::move(footprint)},
                     {"floor", room.floorZ},
                     {"ceiling", room.ceilingZ}});
  }
  truth["rooms"] = std::move(rooms);

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Vec3d> lo(model.elements.size(), Vec3d::Constant(inf));
  std::vector<Vec3d> hi(model.elements.size(), Vec3d::Constant(-inf));
  for (std::size_t t = 0; t < model.mesh.triangles.size() && t < model.triangleElement.size();
       ++t) {
    const std::uint32_t e = model.triangleElement[t];
    if (e >= model.elements.size()) continue;
    for (std::uint32_t v : model.mesh.triangles[t]) {
      const Vec3d p = model.origin + model.mesh.vertices[v].cast<double>();
      lo[e] = lo[e].cwiseMin(p);
      hi[e] = hi[e].cwiseMax(p);
    }
  }
  Json elements = Json::array();
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    if (!(lo[e].x() <= hi[e].x())) continue;  // No triangles.
    const ModelElement& element = model.elements[e];
    elements.push_back({{"globalId", element.globalId},
                        {"type", element.type},
                        {"name", element.name},
                        {"storey", element.storey},
                        {"min", point(lo[e])},
                        {"max", point(hi[e])}});
  }
  truth["elements"] = std::move(elements);
  writeFileAtomically(path, truth.dump(1) + "\n");
}

}  // namespace plumb
