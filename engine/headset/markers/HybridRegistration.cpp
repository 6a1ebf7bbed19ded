#include "headset/markers/HybridRegistration.h"

#include <Eigen/Geometry>
#include <cmath>

#include "headset/registration/Icp.h"
#include "headset/registration/Scoring.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

double angleDeg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d delta = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
  return Eigen::AngleAxisd(delta).angle() * 180 / M_PI;
}

double distanceM(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

std::string metres(double m) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f m", m);
  return buffer;
}

}  // namespace

const char* poseMethodName(PoseMethod method) {
  switch (method) {
    case PoseMethod::Geometry:
      return "geometry";
    case PoseMethod::Markers:
      return "markers";
    case PoseMethod::Hybrid:
      return "hybrid";
    case PoseMethod::None:
      break;
  }
  return "none";
}

int markerWorkspace(const std::vector<PackMarker>& markers, const MarkerPose& pose) {
  for (const MarkerResidual& r : pose.residuals)
    for (const PackMarker& m : markers)
      if (m.id == r.id && !r.rejected && m.workspace >= 0) return m.workspace;
  return -1;
}

HybridPose combineWithMarkers(const Pack& pack, const PreparedScan& scan,
                              const RegistrationResult& geometry, const MarkerPose& markers,
                              const RegistrationOptions& options, const HybridOptions& hybrid) {
  HybridRoom room;
  room.workspace = markerWorkspace(pack.markers, markers);
  if (room.workspace < 0) room.workspace = geometry.workspace;
  if (room.workspace >= 0 && std::size_t(room.workspace) < pack.workspaces.size())
    room.base = &pack.workspaces[std::size_t(room.workspace)].level(PackLevelId::Base);
  room.origin = pack.origin;
  room.baseM = pack.parameters.baseM;
  return combineWithMarkers(room, scan, geometry, markers, options, hybrid);
}

HybridPose combineWithMarkers(const HybridRoom& room, const PreparedScan& scan,
                              const RegistrationResult& geometry, const MarkerPose& markers,
                              const RegistrationOptions& options, const HybridOptions& hybrid) {
  HybridPose out;
  const bool geometryRegistered = geometry.status == RegistrationStatus::Registered;
  if (!markers.found) {
    if (geometryRegistered) {
      out.method = PoseMethod::Geometry;
      out.T_bim_from_world = geometry.T_bim_from_world;
      out.workspace = geometry.workspace;
      out.fitness = geometry.fitness;
      out.inlierRmse = geometry.inlierRmse;
      out.reason = "no marker pose (" + markers.reason + "); geometry registered";
    } else {
      out.reason = "no marker pose (" + markers.reason + ") and geometry is " +
                   registrationStatusName(geometry.status) + ": " + geometry.reason;
    }
    return out;
  }
  out.method = PoseMethod::Markers;
  out.T_bim_from_world = markers.T_bim_from_world;
  out.workspace = room.workspace;
  if (!room.base || room.base->points.empty()) {
    out.reason = "marker pose; no workspace to check it against";
    return out;
  }

  // Multi-scale ICP from the marker pose against the markers' workspace (scan frame ->
  // pack frame, as registration works).
  const PackLevel& base = *room.base;
  const auto baseM = float(room.baseM);
  const Eigen::Matrix4f start =
      packFromScan(markers.T_bim_from_world, room.origin, scan.scanFromWorld);
  IcpOptions icp;
  icp.convergence = options.icpConvergence;
  for (float f : options.icpRadiusFactors)
    icp.phases.push_back({f * baseM, options.polishIterationsPerPhase});
  const float largest = icp.phases.empty() ? 3 * baseM : icp.phases.front().radiusM;
  const RadiusGrid icpGrid(base.points, largest);
  const std::vector<Vec3f> source = stridedSubset(scan.base.points, options.polishSourcePoints);
  const Eigen::Matrix4f refined =
      icpPointToPlane(source, base.points, base.normals, icpGrid, start, icp).transform;
  const ScoreDistances distances = scoreDistances(options, baseM);
  const RadiusGrid fitGrid(base.points, distances.fit);
  const std::vector<Vec3f> scoreSource = stridedSubset(scan.base.points, options.scoreSourcePoints);
  const SurfaceCloud model{base.points, base.normals, fitGrid};
  const Fitness fit = fitnessOf(scoreSource, refined, model, distances.fit, distances.onSurface);
  const Eigen::Matrix4d corrected = bimFromWorld(refined, room.origin, scan.scanFromWorld);
  const double moved = distanceM(corrected, markers.T_bim_from_world);
  const double turned = angleDeg(corrected, markers.T_bim_from_world);
  if (fit.share < hybrid.minFitness || moved > hybrid.correctionM ||
      turned > hybrid.correctionDeg) {
    const Fitness atMarker =
        fitnessOf(scoreSource, start, model, distances.fit, distances.onSurface);
    out.fitness = atMarker.share;
    out.inlierRmse = atMarker.rmse;
    out.reason = "marker pose; the geometry did not confirm it (fitness " +
                 std::to_string(fit.share).substr(0, 5) + ", moved " + metres(moved) + ")";
    return out;
  }
  out.method = PoseMethod::Hybrid;
  out.T_bim_from_world = corrected;
  out.fitness = fit.share;
  out.inlierRmse = fit.rmse;
  out.reason = "marker pose refined by the geometry (moved " + metres(moved) + ", turned " +
               std::to_string(turned).substr(0, 4) + " deg)";
  if (geometry.status != RegistrationStatus::Failed &&
      distanceM(geometry.T_bim_from_world, corrected) > hybrid.correctionM)
    out.reason += std::string("; geometry alone was ") + registrationStatusName(geometry.status) +
                  " at a pose " + metres(distanceM(geometry.T_bim_from_world, corrected)) +
                  " away: the marker decided";
  return out;
}

}  // namespace plumb
