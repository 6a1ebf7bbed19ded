#include "desktop/sim/WalkSimulator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "desktop/raycast/RayScene.h"
#include "desktop/sim/AsBuiltVariety.h"
#include "desktop/sim/LongThrowLut.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/sim/SimulatedCapture.h"

namespace plumb {
namespace {

/// A seed for room `room` of the walk `seed`, unrelated to its neighbours' (splitmix64):
/// generators seeded with nearby numbers start alike, and so would the rooms' deviations (three
/// walls built 5 cm off the same way).
std::uint64_t roomSeed(std::uint64_t seed, int room) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ull + std::uint64_t(room) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// The deviations of every room `rooms` names, drawn as for a sweep there, each element once.
DeviationSpec drawWalkAsBuilt(const Model& model, const Pack& pack, const std::vector<int>& rooms,
                              std::uint64_t seed) {
  DeviationSpec spec;
  spec.seed = seed;
  std::set<std::string> changed;
  for (const int room : rooms) {
    const DeviationSpec one = drawAsBuilt(model, pack, std::size_t(room), roomSeed(seed, room));
    for (const ElementMove& m : one.move)
      if (changed.insert(m.globalId).second) spec.move.push_back(m);
    for (const std::string& id : one.remove)
      if (changed.insert(id).second) spec.remove.push_back(id);
    spec.clutter.insert(spec.clutter.end(), one.clutter.begin(), one.clutter.end());
  }
  return spec;
}

/// The as-built site the walk sees: doors on the way open, deviations in the rooms entered,
/// clutter kept clear of the path.
AsBuiltScene walkAsBuilt(const Model& model, const Pack& pack, const WalkRoute& route,
                         const WalkOptions& o, const std::vector<std::string>& doorsInTheWay) {
  const Model site = withDoorsOpen(model, &doorsInTheWay);
  DeviationSpec spec;
  std::vector<Vec3f> spots;
  if (o.asBuilt) {
    spec = drawWalkAsBuilt(site, pack, route.rooms, o.seed);
    for (const int room : route.rooms) {
      const std::vector<Vec3f>& probes = pack.workspaces[std::size_t(room)].probes;
      spots.insert(spots.end(), probes.begin(), probes.end());
    }
  }
  std::vector<Vec3f> path = route.trail;
  path.insert(path.end(), route.corners.begin(), route.corners.end());
  return buildAsBuiltScene(site, spec, spots, path, kClutterClearOfWalkM);
}

}  // namespace

WalkTruth simulateWalk(const Model& model, const Pack& pack, const WalkOptions& o,
                       RecordingWriter& writer, const Progress& progress) {
  progress.update("planning the walk", 0.0);
  WalkTruth truth;
  truth.route = planWalkRoute(model, pack, o.route);
  const WalkTrajectory walk = walkTrajectory(truth.route, o.motion, o.drift, o.seed * 31 + 1);
  truth.jumps = walk.jumps;
  truth.driftPercent = walk.driftPercent;
  const AsBuiltScene asBuilt = walkAsBuilt(model, pack, truth.route, o, truth.route.openDoors);
  truth.deviations = asBuilt.summary;
  const RayScene scene(asBuilt.mesh);
  const std::vector<Vec3f> lut = o.lut.empty() ? syntheticLongThrowLut() : o.lut;
  const Eigen::Matrix4d cam2rig = simulatedRigToCamera().inverse();
  Eigen::Matrix4d bimFromMesh = Eigen::Matrix4d::Identity();
  bimFromMesh.topRightCorner<3, 1>() = model.origin;
  const Eigen::Matrix4d T_bim_from_truth = bimFromMesh * walk.T_mesh_from_world;
  for (std::size_t f = 0; f < walk.poses.size(); ++f) {
    progress.update("simulating the walk", double(f) / double(walk.poses.size()));
    const WalkHeadPose& pose = walk.poses[f];
    const CleanFrame clean =
        castDepthFrame(scene, asBuilt, lut, walk.T_mesh_from_world * pose.truth * cam2rig);
    DepthFrame frame;
    frame.timestamp = kSimulatedFirstTimestamp + std::uint64_t(std::llround(pose.timeS * 1e7));
    frame.depthMm = applyLongThrowNoise(clean, o.noise, o.seed * 1000003ull + f);
    frame.activeBrightness = activeBrightness(clean);
    frame.rig2world = pose.reported;
    writer.add(frame);
    truth.framePoses.push_back({frame.timestamp,
                                T_bim_from_truth * pose.truth * pose.reported.inverse(),
                                truth.route.workspaceAt(pose.floorMesh), pose.walkedM});
  }
  const WalkHeadPose& last = walk.poses.back();
  truth.endDriftM =
      (last.reported.topRightCorner<3, 1>() - last.truth.topRightCorner<3, 1>()).norm();
  return truth;
}

std::string WalkTruth::json(const Pack& pack) const {
  nlohmann::json j;
  j["T_bim_from_world"] = matrixRowMajor(framePoses.front().T_bim_from_world);
  j["walk"] = true;
  j["lengthM"] = route.lengthM;
  j["driftPercent"] = driftPercent;
  j["endDriftM"] = endDriftM;
  j["frames"] = framePoses.size();
  nlohmann::json rooms = nlohmann::json::array();
  for (const int w : route.rooms)
    rooms.push_back({{"workspace", w}, {"name", pack.workspaces[std::size_t(w)].name}});
  j["rooms"] = rooms;
  j["openDoors"] = route.openDoors;
  nlohmann::json jumps = nlohmann::json::array();
  const auto stamp = [](double s) {
    return kSimulatedFirstTimestamp + std::uint64_t(std::llround(s * 1e7));
  };
  for (const TrackingJump& jump : this->jumps)
    jumps.push_back({{"lostAt", stamp(jump.lostAtS)},
                     {"foundAt", stamp(jump.foundAtS)},
                     {"walkedM", jump.walkedM},
                     {"moveM", jump.moveM},
                     {"turnDeg", jump.turnDeg}});
  j["jumps"] = jumps;
  nlohmann::json poses = nlohmann::json::array();
  for (const WalkFramePose& p : framePoses)
    poses.push_back({{"timestamp", p.timestamp},
                     {"T_bim_from_world", matrixRowMajor(p.T_bim_from_world)},
                     {"workspace", p.workspace},
                     {"walkedM", p.walkedM}});
  j["framePoses"] = poses;
  j["deviations"] = deviationsJson(deviations);
  return j.dump(1) + "\n";
}

}  // namespace plumb
