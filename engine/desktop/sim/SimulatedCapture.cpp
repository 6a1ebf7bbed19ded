#include "desktop/sim/SimulatedCapture.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "headset/common/Error.h"
#include "headset/registration/Registration.h"

namespace plumb {

bool floorToStandOn(const RayScene& scene, const Vec3f& floor) {
  const Vec3f down = -Vec3f::UnitZ();
  constexpr float kStep = 1e-3f, kLayersM = 0.1f, kObjectM = 1.5f;
  float travelled = kStep;
  for (int surfaces = 0; surfaces < 8; ++surfaces) {
    const RayHit hit = scene.intersect(floor + travelled * down, down);
    if (!hit.hit() || travelled + hit.distance > kObjectM) return true;
    travelled += hit.distance;
    if (hit.frontFace(down) && travelled > kLayersM) return false;
    travelled += kStep;
  }
  return true;
}

std::vector<Vec3f> standingFloors(const PackWorkspace& ws, const RayScene& scene) {
  std::vector<Vec3f> floors;
  for (const Vec3f& p : ws.probes) {
    const RayHit down = scene.intersect(p, -Vec3f::UnitZ());
    if (!down.hit() || down.distance < 1.0f || down.distance > 2.2f) continue;
    if (scene.closest(p, 0.6f).found()) continue;
    const Vec3f floor = p - Vec3f(0, 0, down.distance);
    if (floorToStandOn(scene, floor)) floors.push_back(floor);
  }
  if (floors.empty()) {
    for (const Vec3f& p : ws.probes) {
      const RayHit down = scene.intersect(p, -Vec3f::UnitZ());
      if (down.hit() && down.distance < 2.5f) floors.emplace_back(p - Vec3f(0, 0, down.distance));
    }
  }
  if (floors.empty())
    throw Error(ErrorCode::InvalidArgument, {},
                "workspace '" + ws.name + "' has no standing point");
  return floors;
}

CleanFrame castDepthFrame(const RayScene& scene, const AsBuiltScene& asBuilt,
                          const std::vector<Vec3f>& lut, const Eigen::Matrix4d& camToScene) {
  const Eigen::Matrix3f rotation = camToScene.topLeftCorner<3, 3>().cast<float>();
  const Vec3f origin = camToScene.topRightCorner<3, 1>().cast<float>();
  const std::size_t pixels = lut.size();
  CleanFrame clean;
  clean.rangeM.assign(pixels, std::numeric_limits<float>::infinity());
  clean.incidenceCos.assign(pixels, 0.0f);
  clean.pointCam.assign(pixels, Vec3f::Zero());
  clean.normalCam.assign(pixels, Vec3f::Zero());
  clean.element.assign(pixels, -1);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels, 1024), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Vec3f dir = rotation * lut[i];
      const RayHit hit = scene.intersect(origin, dir);
      if (!hit.hit()) continue;
      const Vec3f facing = hit.normal.dot(dir) < 0 ? hit.normal : Vec3f(-hit.normal);
      clean.rangeM[i] = hit.distance;
      clean.incidenceCos[i] = -facing.dot(dir);
      clean.pointCam[i] = hit.distance * lut[i];
      clean.normalCam[i] = rotation.transpose() * facing;
      clean.element[i] = asBuilt.triangleElement[hit.triangle];
    }
  });
  scene.countRays(pixels);
  return clean;
}

Eigen::Matrix4d bimFromCaptureStart(double headingDeg, const Vec3d& eyeBim) {
  const double psi = (headingDeg - 90.0) * M_PI / 180.0;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            levelFromWorld().cast<double>().topLeftCorner<3, 3>();
  m.topRightCorner<3, 1>() = eyeBim;
  return m;
}

nlohmann::json matrixRowMajor(const Eigen::Matrix4d& m) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) j.push_back(m(r, c));
  return j;
}

nlohmann::json deviationsJson(const AsBuiltScene::Summary& deviations) {
  nlohmann::json clutter = nlohmann::json::array();
  for (const PlacedClutter& c : deviations.clutter)
    clutter.push_back({{"kind", c.kind},
                       {"centreM", {c.centreM.x(), c.centreM.y(), c.centreM.z()}},
                       {"sizeM", {c.sizeM.x(), c.sizeM.y(), c.sizeM.z()}},
                       {"yawRad", c.yawRad}});
  nlohmann::json moved = nlohmann::json::array();
  for (const ElementMove& m : deviations.moved)
    moved.push_back(
        {{"globalId", m.globalId}, {"offsetM", {m.offsetM.x(), m.offsetM.y(), m.offsetM.z()}}});
  return {{"clutter", clutter}, {"removed", deviations.removed}, {"moved", moved}};
}

}  // namespace plumb
