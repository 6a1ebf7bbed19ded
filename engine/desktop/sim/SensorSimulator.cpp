#include "desktop/sim/SensorSimulator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "desktop/raycast/RayScene.h"
#include "desktop/sim/LongThrowLut.h"
#include "desktop/sim/SimulatedCapture.h"
#include "headset/common/Error.h"
#include "headset/registration/Registration.h"

namespace plumb {
namespace {

/// Where a walk of up to `maxM` from `start` ends: a standing point at least half as far whose
/// eye point is in plain view of the start's, picked at random; `start` when there is none.
Vec3f walkEnd(const std::vector<Vec3f>& floors, const Vec3f& start, double maxM, float eyeM,
              const RayScene& scene, std::mt19937_64& rng) {
  std::vector<Vec3f> ends;
  const Vec3f eye = start + Vec3f(0, 0, eyeM);
  for (const Vec3f& f : floors) {
    const Vec3f step = f - start;
    const float length = step.norm();
    if (length < 0.5 * maxM || length > maxM) continue;
    const RayHit hit = scene.intersect(eye, step / length);
    if (!hit.hit() || hit.distance > length + 0.5f) ends.push_back(f);
  }
  if (ends.empty()) return start;
  return ends[std::uniform_int_distribution<std::size_t>(0, ends.size() - 1)(rng)];
}

/// rig -> camera (OpenCV axes) for a camera looking ahead (the rig's -z), `downDeg` down, at
/// `position` in the rig (y up).
Eigen::Matrix4d rigToCameraLookingAhead(double downDeg, const Eigen::Vector3d& position) {
  const double down = downDeg * M_PI / 180.0;
  Eigen::Matrix3d camInRig;  // columns: camera x, y, z in rig coordinates
  camInRig.col(0) = Eigen::Vector3d(1, 0, 0);
  camInRig.col(2) = Eigen::Vector3d(0, -std::sin(down), -std::cos(down));
  camInRig.col(1) = camInRig.col(2).cross(camInRig.col(0));
  Eigen::Matrix4d rig2cam = Eigen::Matrix4d::Identity();
  rig2cam.topLeftCorner<3, 3>() = camInRig.transpose();
  rig2cam.topRightCorner<3, 1>() = -camInRig.transpose() * position;
  return rig2cam;
}

}  // namespace

Eigen::Matrix4d randomAppStart(double maxDistanceM, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const double distance = maxDistanceM * std::sqrt(unit(rng));  // uniform over the disc
  const double direction = 2 * M_PI * unit(rng);
  const double yaw = 2 * M_PI * unit(rng);
  Eigen::Matrix4d startInWorld = Eigen::Matrix4d::Identity();
  startInWorld.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  startInWorld.topRightCorner<3, 1>() = Eigen::Vector3d(
      distance * std::cos(direction), unit(rng) - 0.5, distance * std::sin(direction));
  return startInWorld;
}

Eigen::Matrix4d simulatedRigToCamera() {
  return rigToCameraLookingAhead(10.0, Eigen::Vector3d(0, 0.02, -0.08));
}

Eigen::Matrix4d simulatedRigToPvCamera() {
  return rigToCameraLookingAhead(0.0, Eigen::Vector3d(0, 0.03, -0.09));
}

namespace {

/// Whether `marker` is worth a PV frame from the camera `T_bim_from_camera`: in front, facing
/// it, within range and inside the image.
bool markerInView(const PackMarker& marker, const Eigen::Matrix4d& T_bim_from_camera,
                  const PvCamera& camera, double rangeM) {
  const Vec3d c = (T_bim_from_camera.inverse() * marker.centreBim().homogeneous()).head<3>();
  if (c.z() < 0.2 || c.norm() > rangeM) return false;
  const Vec3d facing = T_bim_from_camera.topLeftCorner<3, 3>().transpose() *
                       -marker.T_bim_from_marker.block<3, 1>(0, 2);
  if (facing.dot(-c.normalized()) < 0.3) return false;  // seen too obliquely or from behind
  const double u = camera.intrinsics.cx + camera.intrinsics.fx * c.x() / c.z();
  const double v = camera.intrinsics.cy + camera.intrinsics.fy * c.y() / c.z();
  const double margin = 0.1 * camera.width;
  return u > margin && u < camera.width - margin && v > margin && v < camera.height - margin;
}

/// Where the capture stands (mesh frame) and, for a roam, where its walk ends; the workspace.
struct StandingPlace {
  Vec3f standing = Vec3f::Zero();
  std::optional<Vec3f> walkEnd;
  int workspace = -1;
  std::string workspaceName;
};

StandingPlace standingPlace(const Model& model, const Pack& pack, const SimulationOptions& o,
                            const RayScene& bimScene, std::mt19937_64& rng) {
  StandingPlace place;
  if (o.standingBim) {
    place.standing = (*o.standingBim - model.origin).cast<float>();
    return place;
  }
  if (o.workspace < 0 || o.workspace >= int(pack.workspaces.size()))
    throw Error(ErrorCode::InvalidArgument, {},
                "workspace " + std::to_string(o.workspace) + " is not in the pack (0.." +
                    std::to_string(int(pack.workspaces.size()) - 1) + ")");
  const PackWorkspace& ws = pack.workspaces[std::size_t(o.workspace)];
  const std::vector<Vec3f> floors = standingFloors(ws, bimScene);
  std::mt19937_64 pick(rng());
  place.standing = floors[std::uniform_int_distribution<std::size_t>(0, floors.size() - 1)(pick)];
  if (o.roamM > 0)
    place.walkEnd = walkEnd(floors, place.standing, o.roamM, float(o.eyeHeightM), bimScene, pick);
  place.workspace = o.workspace;
  place.workspaceName = ws.name;
  return place;
}

/// The PV camera at frame `f`, when a printed marker is in view: rendered where the head truly
/// is, and placed where the device's tracking says it is. The first code seen also gives the
/// device's own QR pose.
void addPvFrame(const SimulationOptions& o, const RayScene& scene, const Vec3d& modelOrigin,
                const HeadPose& pose, std::uint64_t timestamp, std::size_t f, std::mt19937_64& rng,
                Simulation& out) {
  const Eigen::Matrix4d pvToRig = simulatedRigToPvCamera().inverse();
  const Eigen::Matrix4d T_bim_from_camera = out.truth.T_bim_from_world * pose.truth * pvToRig;
  const PackMarker* seen = nullptr;
  for (const PackMarker& m : o.pvMarkers)
    if (!seen && markerInView(m, T_bim_from_camera, o.pvCamera, o.pvRangeM)) seen = &m;
  if (!seen) return;
  if (!out.pv) {
    out.pv = PvStream{
        o.pvCamera.width, o.pvCamera.height, o.pvCamera.intrinsics.cx, o.pvCamera.intrinsics.cy, {},
        std::nullopt};
    // What the device's own QR API reports for the first code it sees: the code in the world
    // frame, within its stated jitter (2.5 mm) and a few tenths of a degree.
    std::normal_distribution<double> jitter(0, 0.0025 / 2), turn(0, 0.3 * M_PI / 180);
    Eigen::Matrix4d noise = Eigen::Matrix4d::Identity();
    noise.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(turn(rng), Vec3d::UnitX()) *
                                   Eigen::AngleAxisd(turn(rng), Vec3d::UnitY()))
                                      .toRotationMatrix();
    noise.topRightCorner<3, 1>() = Vec3d(jitter(rng), jitter(rng), jitter(rng));
    out.pv->deviceQrPose = out.truth.T_bim_from_world.inverse() * seen->T_bim_from_marker * noise;
  }
  PvRenderOptions render;
  render.supersample = 2;
  render.seed = o.seed * 7919 + f;
  out.pvGrey.push_back(
      renderPvFrame(&scene, modelOrigin, o.pvMarkers, T_bim_from_camera, o.pvCamera, render)
          .pixels);
  out.pv->frames.push_back({timestamp, o.pvCamera.intrinsics.fx, o.pvCamera.intrinsics.fy,
                            pose.reported * pvToRig * pvFromCvCamera()});
}

}  // namespace

Simulation simulateSweep(const Model& model, const Pack& pack, const SimulationOptions& o,
                         const Progress& progress) {
  const RayScene bimScene(model.mesh);
  Simulation out;
  SimulationTruth& truth = out.truth;
  std::mt19937_64 rng(o.seed);
  const StandingPlace place = standingPlace(model, pack, o, bimScene, rng);
  truth.workspace = place.workspace;
  truth.workspaceName = place.workspaceName;
  const std::vector<Vec3f> roomProbes = truth.workspace >= 0
                                            ? pack.workspaces[std::size_t(truth.workspace)].probes
                                            : std::vector<Vec3f>{};
  const AsBuiltScene asBuilt = buildAsBuiltScene(model, o.deviations, roomProbes, place.standing);
  truth.deviations = asBuilt.summary;
  const RayScene scene(asBuilt.mesh);

  truth.headingDeg =
      o.headingDeg ? *o.headingDeg : std::uniform_real_distribution<double>(0, 360)(rng);
  truth.standingBim = model.origin + place.standing.cast<double>();
  truth.T_bim_from_world = bimFromCaptureStart(
      truth.headingDeg, truth.standingBim + Eigen::Vector3d(0, 0, o.eyeHeightM));
  SweepOptions sweep = o.sweep;
  if (place.walkEnd) {
    const Vec3d walkBim = (*place.walkEnd - place.standing).cast<double>();
    sweep.walkM = truth.T_bim_from_world.topLeftCorner<3, 3>().transpose() * walkBim;
  }
  truth.walkM = sweep.walkM.norm();
  // The app started elsewhere: the world frame moves, the head's path in the building does not.
  truth.T_bim_from_world = truth.T_bim_from_world * o.worldFromCaptureStart.inverse();

  Recording& rec = out.recording;
  rec.lut = o.lut.empty() ? syntheticLongThrowLut() : o.lut;
  if (rec.lut.size() != std::size_t(kLongThrowWidth) * kLongThrowHeight)
    throw Error(ErrorCode::InvalidArgument, {}, "the ray table must have 320 x 288 entries");
  rec.rig2cam = simulatedRigToCamera();
  std::vector<HeadPose> poses = sweepTrajectory(sweep, rng());
  for (HeadPose& pose : poses) {
    pose.truth = o.worldFromCaptureStart * pose.truth;
    pose.reported = o.worldFromCaptureStart * pose.reported;
  }
  const Eigen::Matrix4d cam2rig = rec.rig2cam.inverse();
  Eigen::Matrix4d meshFromBim = Eigen::Matrix4d::Identity();
  meshFromBim.topRightCorner<3, 1>() = -model.origin;
  for (std::size_t f = 0; f < poses.size(); ++f) {
    progress.update("simulating depth frames", double(f) / double(poses.size()));
    const CleanFrame clean = castDepthFrame(
        scene, asBuilt, rec.lut, meshFromBim * truth.T_bim_from_world * poses[f].truth * cam2rig);
    DepthFrame frame;
    frame.timestamp = kSimulatedFirstTimestamp + std::uint64_t(std::llround(poses[f].timeS * 1e7));
    frame.depthMm = applyLongThrowNoise(clean, o.noise, o.seed * 1000003ull + f);
    frame.activeBrightness = activeBrightness(clean);
    frame.rig2world = poses[f].reported;
    if (!o.pvMarkers.empty() && f % std::size_t(std::max(1, o.pvEveryFrames)) == 0)
      addPvFrame(o, scene, model.origin, poses[f], frame.timestamp, f, rng, out);
    rec.frames.push_back(std::move(frame));
  }
  return out;
}

std::string Simulation::truthJson() const {
  nlohmann::json j;
  j["T_bim_from_world"] = matrixRowMajor(truth.T_bim_from_world);
  j["workspace"] = truth.workspace;
  j["workspaceName"] = truth.workspaceName;
  j["standingBim"] = {truth.standingBim.x(), truth.standingBim.y(), truth.standingBim.z()};
  j["headingDeg"] = truth.headingDeg;
  j["walkM"] = truth.walkM;
  j["frames"] = recording.frames.size();
  j["deviations"] = deviationsJson(truth.deviations);
  return j.dump(1) + "\n";
}

}  // namespace plumb
