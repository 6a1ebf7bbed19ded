#include "desktop/prep/SitePreparation.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <unordered_map>

#include "desktop/prep/ShellSampler.h"
#include "desktop/prep/SpaceContainment.h"
#include "desktop/prep/SphereDirections.h"
#include "desktop/prep/VisibilityGraph.h"
#include "desktop/prep/WorkspaceClustering.h"
#include "desktop/raycast/RayScene.h"
#include "headset/features/Fpfh.h"
#include "headset/features/Normals.h"
#include "headset/spatial/VoxelDecimation.h"

namespace plumb {
namespace {

using Clock = std::chrono::steady_clock;

class StageTimer {
 public:
  explicit StageTimer(std::vector<StageTime>& stages) : stages_(stages) {}
  double lap(const std::string& name) {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    stages_.push_back({name, s});
    last_ = now;
    return s;
  }

 private:
  std::vector<StageTime>& stages_;
  Clock::time_point last_ = Clock::now();
};

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

void validate(const PackParameters& p) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw Error(ErrorCode::InvalidArgument, {}, what);
  };
  require(p.gridM > 0 && p.probeM > 0 && p.probeM <= p.gridM,
          "grid and probe spacing must be positive, with probe <= grid");
  require(p.rays >= 6 && p.rays <= 100000, "rays per probe must be between 6 and 100000");
  require(p.baseM > 0 && p.fineM >= p.baseM && p.coarseM >= p.fineM,
          "voxel sizes must satisfy 0 < base <= fine <= coarse");
  require(p.normalRadiusFactor > 0 && p.fpfhRadiusFactor > 0 && p.normalMaxNeighbors >= 3,
          "normal and FPFH radii must be positive, with at least 3 neighbours");
  require(p.probeClearanceM >= 0 && p.visibilityRadiusM > 0 && p.visibilityPairsPerProbe > 0,
          "clearance, visibility radius and sight lines per probe must be positive");
  require(p.mergeVisibility > 0 && p.mergeVisibility <= 1, "merge visibility must be in (0, 1]");
}

std::string workspaceName(const std::vector<PackSpaceLink>& spaces, std::size_t index) {
  if (spaces.empty()) return "Workspace " + std::to_string(index + 1);
  const auto label = [](const PackSpaceLink& s) {
    std::string text = s.name;
    if (!s.longName.empty() && s.longName != s.name) text += (text.empty() ? "" : " ") + s.longName;
    return text.empty() ? s.globalId : text;
  };
  std::string name = label(spaces.front());
  for (std::size_t i = 1; i < spaces.size(); ++i) {
    if (spaces[i].probeCount * 4 >= spaces.front().probeCount) name += " + " + label(spaces[i]);
  }
  return name;
}

void buildLevel(const ShellSamples& shell, const std::vector<Vec3f>& probes,
                const std::vector<std::uint32_t>& triangleElement, float voxelM, bool withFeatures,
                const PackParameters& parameters, PackLevel& level) {
  level.voxelM = voxelM;
  const std::vector<std::uint32_t> kept = voxelDecimate(shell.points, voxelM);
  std::vector<Vec3f> viewpoints;
  level.points.reserve(kept.size());
  for (std::uint32_t k : kept) {
    level.points.push_back(shell.points[k]);
    level.elements.push_back(triangleElement[shell.triangles[k]]);
    viewpoints.push_back(probes[shell.probes[k]]);
  }
  NormalOptions normals;
  normals.radiusM = float(parameters.normalRadiusFactor) * voxelM;
  normals.maxNeighbors = std::size_t(parameters.normalMaxNeighbors);
  level.normals = estimateNormals(level.points, viewpoints, normals).normals;
  if (withFeatures) {
    level.fpfhRadiusM = float(parameters.fpfhRadiusFactor) * voxelM;
    level.fpfh =
        quantizeFpfh(computeFpfh(level.points, level.normals, FpfhOptions{level.fpfhRadiusM}));
  }
}

/// A navigable probe that is not standing takes the workspace of the nearest labelled probe
/// below it in its lattice column (the floor ray proved the column below it is open).
void assignProbesAboveStanding(const ProbeField& field, const std::vector<std::uint32_t>& navigable,
                               const std::vector<bool>& isStanding,
                               std::vector<std::int32_t>& workspaceOfProbe) {
  std::unordered_map<std::uint64_t, std::uint32_t> byLattice;
  const auto key = [](const Eigen::Vector3i& v) {
    return (std::uint64_t(std::uint32_t(v.x())) << 42) ^
           (std::uint64_t(std::uint32_t(v.y())) << 21) ^ std::uint64_t(std::uint32_t(v.z()));
  };
  for (std::uint32_t i : navigable) byLattice.emplace(key(field.lattice[i]), i);
  // Lattice order is z-major, so every probe below has been settled before the ones above.
  for (std::uint32_t i : navigable) {
    if (isStanding[i]) continue;
    Eigen::Vector3i below = field.lattice[i];
    below.z() -= 1;
    const auto it = byLattice.find(key(below));
    if (it != byLattice.end()) workspaceOfProbe[i] = workspaceOfProbe[it->second];
  }
}

}  // namespace

SitePreparation prepareSite(const Model& model, const PackParameters& parameters,
                            const Progress& progress) {
  validate(parameters);
  SitePreparation out;
  StageTimer timer(out.stages);
  const RayScene scene(model.mesh);
  const SpaceContainment containment(model.spaces);
  timer.lap("scene");

  out.probes = placeProbes(model.mesh, scene, parameters, progress, containment);
  out.raySeconds += timer.lap("probes");
  std::vector<std::uint32_t> navigable;
  for (std::uint32_t i = 0; i < out.probes.positions.size(); ++i) {
    if (out.probes.status[i] == ProbeStatus::Navigable) navigable.push_back(i);
  }
  if (navigable.empty())
    throw Error(ErrorCode::NotABuilding, model.path,
                "no enclosed navigable space: no probe lies between walls, floor and ceiling");

  // Only probes where a person could stand take part in the clustering; probes high in a
  // double-height space or a stair void join the room whose floor they are over.
  std::vector<std::uint32_t> standing;
  std::vector<bool> isStanding(out.probes.positions.size(), false);
  for (std::uint32_t i : navigable) {
    const Vec3f& p = out.probes.positions[i];
    RayHit floor = scene.intersect(p, -Vec3f::UnitZ());
    if (!floor.hit()) floor = containment.boundaryHitFromInside(p, -Vec3f::UnitZ());
    if (floor.hit() && floor.distance <= parameters.standingHeightM) {
      standing.push_back(i);
      isStanding[i] = true;
    }
  }
  scene.countRays(navigable.size());
  if (standing.empty())
    throw Error(ErrorCode::NotABuilding, model.path, "no probe stands on a floor");
  const VisibilityGraph graph = sampleVisibility(out.probes, standing, scene, parameters, progress);
  out.sightLinesTested = graph.tested.size();
  out.sightLinesVisible = graph.visibleCount();
  out.raySeconds += timer.lap("visibility");
  progress.update("grouping workspaces", 0.0);
  const std::vector<std::int32_t> cluster =
      clusterWorkspaces(std::uint32_t(standing.size()), graph, parameters);
  out.workspaceOfProbe.assign(out.probes.positions.size(), -1);
  std::int32_t workspaceCount = 0;
  for (std::size_t i = 0; i < standing.size(); ++i) {
    out.workspaceOfProbe[standing[i]] = cluster[i];
    workspaceCount = std::max(workspaceCount, cluster[i] + 1);
  }
  assignProbesAboveStanding(out.probes, navigable, isStanding, out.workspaceOfProbe);
  out.standingProbe = std::move(isStanding);
  timer.lap("workspaces");
  if (workspaceCount == 0)
    throw Error(ErrorCode::NotABuilding, model.path,
                "no workspace could be formed from the probes");

  Pack& pack = out.pack;
  pack.formatVersion = 1;
  pack.createdAt = utcNow();
  pack.sourceName = std::filesystem::path(model.path).filename().string();
  pack.sourceSha256 = model.sha256;
  pack.origin = model.origin;
  pack.parameters = parameters;
  for (const ModelElement& e : model.elements)
    pack.elements.push_back({e.globalId, e.type, e.name, e.storey});
  pack.workspaces.resize(std::size_t(workspaceCount));
  for (std::uint32_t i : navigable) {
    const std::int32_t w = out.workspaceOfProbe[i];
    if (w >= 0) pack.workspaces[std::size_t(w)].probes.push_back(out.probes.positions[i]);
  }

  // IfcSpace links.
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    PackWorkspace& ws = pack.workspaces[w];
    std::map<std::int32_t, std::uint32_t> counts;
    for (const Vec3f& p : ws.probes) {
      const std::int32_t s = containment.spaceAt(p);
      if (s >= 0) ++counts[s];
    }
    for (const auto& [s, count] : counts) {
      const ModelSpace& space = model.spaces[std::size_t(s)];
      ws.spaces.push_back({space.globalId, space.name, space.longName, count});
    }
    std::stable_sort(
        ws.spaces.begin(), ws.spaces.end(),
        [](const PackSpaceLink& a, const PackSpaceLink& b) { return a.probeCount > b.probeCount; });
    ws.name = workspaceName(ws.spaces, w);
  }
  timer.lap("spaces");

  // Shells, levels, normals and features, workspace by workspace.
  double shellSeconds = 0;
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    progress.update("casting shells and features", double(w) / double(pack.workspaces.size()));
    PackWorkspace& ws = pack.workspaces[w];
    std::vector<std::uint64_t> seeds(ws.probes.size());
    for (std::size_t p = 0; p < seeds.size(); ++p)
      seeds[p] = mixSeed(parameters.seed * 0x100000001B3ull + (std::uint64_t(w) << 32) + p);
    const auto shellStart = Clock::now();
    const ShellSamples shell = sampleShell(scene, ws.probes, seeds, parameters);
    shellSeconds += std::chrono::duration<double>(Clock::now() - shellStart).count();
    const float voxels[kPackLevelCount] = {float(parameters.baseM), float(parameters.fineM),
                                           float(parameters.coarseM)};
    for (int l = 0; l < kPackLevelCount; ++l) {
      buildLevel(shell, ws.probes, model.triangleElement, voxels[l], l != int(PackLevelId::Base),
                 parameters, ws.levels[std::size_t(l)]);
    }
    ws.boundsMin = Vec3f::Constant(std::numeric_limits<float>::infinity());
    ws.boundsMax = -ws.boundsMin;
    for (const Vec3f& p : ws.probes) {
      ws.boundsMin = ws.boundsMin.cwiseMin(p);
      ws.boundsMax = ws.boundsMax.cwiseMax(p);
    }
    for (const Vec3f& p : ws.level(PackLevelId::Base).points) {
      ws.boundsMin = ws.boundsMin.cwiseMin(p);
      ws.boundsMax = ws.boundsMax.cwiseMax(p);
    }
  }
  const double shellsAndFeatures = timer.lap("shells+features");
  out.stages.back().seconds = shellsAndFeatures - shellSeconds;
  out.stages.back().stage = "features";
  out.stages.insert(out.stages.end() - 1, StageTime{"shells", shellSeconds});
  out.raySeconds += shellSeconds;
  out.raysCast = scene.raysCast();
  progress.update("casting shells and features", 1.0);
  return out;
}

}  // namespace plumb
