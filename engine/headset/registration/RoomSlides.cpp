#include "headset/registration/RoomSlides.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace plumb {
namespace {

/// The room's standing places, one per `stepM` cell of the plan.
std::vector<Vec3f> places(const PackWorkspace& room, float stepM) {
  std::set<std::pair<long, long>> seen;
  std::vector<Vec3f> out;
  for (const Vec3f& probe : room.probes) {
    const std::pair<long, long> cell{std::lround(probe.x() / stepM),
                                     std::lround(probe.y() / stepM)};
    if (seen.insert(cell).second) out.push_back(probe);
  }
  return out;
}

/// `pose` moved so that it puts the headset (at `headset` in the pack frame) at `to` in plan,
/// turned by `turnRad` about it.
Eigen::Matrix4f movedTo(const Eigen::Matrix4f& pose, const Vec3f& headset, const Vec3f& to,
                        float turnRad) {
  const Vec3f target(to.x(), to.y(), headset.z());
  Eigen::Matrix4f move = Eigen::Matrix4f::Identity();
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(turnRad, Vec3f::UnitZ()).toRotationMatrix();
  move.topLeftCorner<3, 3>() = turn;
  move.topRightCorner<3, 1>() = target - turn * headset;
  return move * pose;
}

}  // namespace

std::vector<YawPose> roomSlides(const ScoredPose& leader, const PackWorkspace& room,
                                const PoseRefiner& refiner, const RegistrationOptions& o) {
  const Vec3f extent = room.boundsMax - room.boundsMin;
  if (o.maxSlides <= 0 || std::max(extent.x(), extent.y()) < o.slideMinRoomM) return {};
  const Vec3f headset = transformPoint(leader.pose, refiner.sensor());
  const double leaderShare = refiner.quickScreen(leader.workspace, leader.pose);
  std::vector<std::pair<double, Eigen::Matrix4f>> fits;
  for (const Vec3f& place : places(room, o.slideStepM)) {
    for (const float turn : {0.0f, 3.14159265f}) {
      const Eigen::Matrix4f start = movedTo(leader.pose, headset, place, turn);
      if (!distinctPoses(leader.pose, start, o.distinctPose, refiner.sensor())) continue;
      const double share = refiner.quickScreen(leader.workspace, start);
      if (share >= o.slideScreenShare * leaderShare) fits.emplace_back(share, start);
    }
  }
  std::stable_sort(fits.begin(), fits.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Eigen::Matrix4f> kept;
  for (const auto& [share, start] : fits) {
    if (int(kept.size()) >= o.maxSlides) break;
    bool distinct = true;
    for (const Eigen::Matrix4f& k : kept)
      distinct = distinct && distinctPoses(k, start, o.slideSeparation, refiner.sensor());
    if (distinct) kept.push_back(start);
  }
  std::vector<YawPose> out;
  out.reserve(kept.size());
  for (const Eigen::Matrix4f& k : kept) out.push_back(yawPoseOf(k));
  return out;
}

}  // namespace plumb
