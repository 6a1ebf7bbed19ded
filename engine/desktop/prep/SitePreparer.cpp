#include "desktop/prep/SitePreparer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <limits>
#include <unordered_map>

#include "desktop/prep/ShellSampler.h"
#include "desktop/prep/SphereDirections.h"
#include "desktop/prep/WorkspaceClustering.h"
#include "headset/common/UtcTime.h"
#include "headset/features/Fpfh.h"
#include "headset/features/Normals.h"
#include "headset/pack/PackFormat.h"
#include "headset/spatial/VoxelDecimation.h"

namespace plumb {

struct SitePreparer::ProbeShell {
  std::vector<Vec3f> points;
  std::vector<std::uint32_t> triangles;
};

struct SitePreparer::BuiltWorkspace {
  std::vector<Vec3f> probes;  ///< To tell a hash collision from the same workspace.
  PackWorkspace workspace;    ///< Its name is set by the caller.
};

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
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

bool sameProbes(const PackParameters& a, const PackParameters& b) {
  return a.gridM == b.gridM && a.probeM == b.probeM && a.probeClearanceM == b.probeClearanceM;
}
bool sameVisibility(const PackParameters& a, const PackParameters& b) {
  return sameProbes(a, b) && a.standingHeightM == b.standingHeightM &&
         a.visibilityRadiusM == b.visibilityRadiusM &&
         a.visibilityPairsPerProbe == b.visibilityPairsPerProbe && a.seed == b.seed;
}
bool sameShells(const PackParameters& a, const PackParameters& b) {
  return a.rays == b.rays && a.maxRangeM == b.maxRangeM && a.seed == b.seed;
}
bool sameLevels(const PackParameters& a, const PackParameters& b) {
  return sameShells(a, b) && a.baseM == b.baseM && a.fineM == b.fineM && a.coarseM == b.coarseM &&
         a.normalRadiusFactor == b.normalRadiusFactor &&
         a.normalMaxNeighbors == b.normalMaxNeighbors && a.fpfhRadiusFactor == b.fpfhRadiusFactor;
}

std::uint64_t positionKey(const Vec3f& p) {
  std::uint32_t bits[3];
  std::memcpy(bits, p.data(), sizeof bits);
  return mixSeed(mixSeed(mixSeed(bits[0]) ^ bits[1]) ^ bits[2]);
}

std::uint64_t probesKey(const std::vector<Vec3f>& probes) {
  std::uint64_t key = mixSeed(probes.size());
  for (const Vec3f& p : probes) key = mixSeed(key ^ positionKey(p));
  return key;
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

/// Halves `probes` across the longest horizontal extent of their bounding box.
std::array<std::vector<Vec3f>, 2> halveAcrossLongestSide(const std::vector<Vec3f>& probes) {
  Vec3f lo = probes.front(), hi = lo;
  for (const Vec3f& p : probes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const int axis = (hi.x() - lo.x()) >= (hi.y() - lo.y()) ? 0 : 1;
  std::vector<float> along;
  for (const Vec3f& p : probes) along.push_back(p[axis]);
  std::nth_element(along.begin(), along.begin() + long(along.size() / 2), along.end());
  const float cut = along[along.size() / 2];
  std::array<std::vector<Vec3f>, 2> parts;
  for (const Vec3f& p : probes) parts[p[axis] < cut ? 0 : 1].push_back(p);
  if (parts[0].empty() || parts[1].empty()) {  // every probe on the cut: split by order
    parts = {};
    for (std::size_t i = 0; i < probes.size(); ++i)
      parts[i < probes.size() / 2 ? 0 : 1].push_back(probes[i]);
  }
  return parts;
}

/// Reports `outer`'s stage over [from, from + span] of its range; shares its cancel flag.
Progress progressShare(const Progress& outer, const std::string& stage, double from, double span) {
  Progress share;
  share.cancel = outer.cancel;
  if (outer.report)
    share.report = [report = outer.report, stage, from, span](const std::string&, double f) {
      report(stage, from + span * f);
    };
  return share;
}

}  // namespace

SitePreparer::SitePreparer(const Model& model)
    : model_(model),
      scene_(std::make_unique<RayScene>(model.mesh)),
      containment_(std::make_unique<SpaceContainment>(model.spaces)) {}

SitePreparer::~SitePreparer() = default;

const WorkspaceLayout& SitePreparer::layout(const PackParameters& parameters,
                                            const Progress& progress) {
  validate(parameters);
  reuse_ = {};
  layoutStages_.clear();
  auto start = Clock::now();
  const auto lap = [&](const char* stage) {
    layoutStages_.push_back({stage, secondsSince(start)});
    start = Clock::now();
  };
  reuse_.probes = probesMadeWith_ && sameProbes(*probesMadeWith_, parameters);
  if (!reuse_.probes) {
    probesMadeWith_.reset();
    visibilityMadeWith_.reset();
    layout_.probes = placeProbes(model_.mesh, *scene_, parameters, progress, *containment_);
    probesMadeWith_ = parameters;
  }
  lap("probes");
  const ProbeField& field = layout_.probes;
  std::vector<std::uint32_t> navigable;
  for (std::uint32_t i = 0; i < field.positions.size(); ++i) {
    if (field.status[i] == ProbeStatus::Navigable) navigable.push_back(i);
  }
  if (navigable.empty())
    throw Error(ErrorCode::NotABuilding, model_.path,
                "no enclosed navigable space: no probe lies between walls, floor and ceiling");

  reuse_.visibility = visibilityMadeWith_ && sameVisibility(*visibilityMadeWith_, parameters);
  if (!reuse_.visibility) {
    visibilityMadeWith_.reset();
    // Only probes where a person could stand take part in the clustering; probes high in a
    // double-height space or a stair void join the room whose floor they are over.
    std::vector<std::uint32_t> standing;
    std::vector<bool> isStanding(field.positions.size(), false);
    for (std::uint32_t i : navigable) {
      const Vec3f& p = field.positions[i];
      RayHit floor = scene_->intersect(p, -Vec3f::UnitZ());
      if (!floor.hit()) floor = containment_->boundaryHitFromInside(p, -Vec3f::UnitZ());
      if (floor.hit() && floor.distance <= parameters.standingHeightM) {
        standing.push_back(i);
        isStanding[i] = true;
      }
    }
    scene_->countRays(navigable.size());
    if (standing.empty())
      throw Error(ErrorCode::NotABuilding, model_.path, "no probe stands on a floor");
    layout_.visibility = sampleVisibility(field, standing, *scene_, parameters, progress);
    layout_.standing = std::move(standing);
    layout_.standingProbe = std::move(isStanding);
    visibilityMadeWith_ = parameters;
  }
  lap("visibility");

  progress.update("grouping workspaces", 0.0);
  const std::vector<std::int32_t> cluster =
      clusterWorkspaces(std::uint32_t(layout_.standing.size()), layout_.visibility, parameters);
  layout_.workspaceOfProbe.assign(field.positions.size(), -1);
  layout_.workspaceCount = 0;
  for (std::size_t i = 0; i < layout_.standing.size(); ++i) {
    layout_.workspaceOfProbe[layout_.standing[i]] = cluster[i];
    layout_.workspaceCount = std::max(layout_.workspaceCount, cluster[i] + 1);
  }
  assignProbesAboveStanding(field, navigable, layout_.standingProbe, layout_.workspaceOfProbe);
  lap("workspaces");
  if (layout_.workspaceCount == 0)
    throw Error(ErrorCode::NotABuilding, model_.path,
                "no workspace could be formed from the probes");
  return layout_;
}

void SitePreparer::castMissingShells(const std::vector<Vec3f>& probes,
                                     const PackParameters& parameters, const Progress& progress) {
  std::vector<Vec3f> missing;
  std::vector<std::uint64_t> seeds;
  for (const Vec3f& p : probes) {
    const std::uint64_t key = positionKey(p);
    if (shells_.count(key)) {
      ++reuse_.shellProbesReused;
      continue;
    }
    missing.push_back(p);
    // A probe's rays are seeded by its position, not by its place in a workspace.
    seeds.push_back(mixSeed(parameters.seed * 0x100000001B3ull ^ key));
  }
  constexpr std::size_t kBatch = 256;  // probes cast in parallel between cancel checks
  for (std::size_t begin = 0; begin < missing.size(); begin += kBatch) {
    progress.update("casting shells", double(begin) / double(missing.size()));
    const std::size_t end = std::min(missing.size(), begin + kBatch);
    const std::vector<Vec3f> batch(missing.begin() + long(begin), missing.begin() + long(end));
    const std::vector<std::uint64_t> batchSeeds(seeds.begin() + long(begin),
                                                seeds.begin() + long(end));
    const auto castStart = Clock::now();
    const ShellSamples samples = sampleShell(*scene_, batch, batchSeeds, parameters);
    reuse_.shellSeconds += secondsSince(castStart);
    std::vector<ProbeShell> cast(batch.size());
    for (std::size_t k = 0; k < samples.points.size(); ++k) {
      ProbeShell& shell = cast[samples.probes[k]];
      shell.points.push_back(samples.points[k]);
      shell.triangles.push_back(samples.triangles[k]);
    }
    for (std::size_t i = 0; i < batch.size(); ++i)
      shells_[positionKey(batch[i])] = std::move(cast[i]);
  }
  reuse_.shellProbesCast += missing.size();
}

PackWorkspace SitePreparer::buildWorkspace(const std::vector<Vec3f>& probes,
                                           const PackParameters& parameters, std::size_t index,
                                           const Progress& progress) {
  validate(parameters);
  reuse_ = {};
  return buildOne(probes, parameters, index, progress);
}

PackWorkspace SitePreparer::buildOne(const std::vector<Vec3f>& probes,
                                     const PackParameters& parameters, std::size_t index,
                                     const Progress& progress) {
  if (probes.empty())
    throw Error(ErrorCode::InvalidArgument, model_.path, "a workspace needs at least one probe");
  if (!shellsMadeWith_ || !sameShells(*shellsMadeWith_, parameters)) {
    shells_.clear();
    shellsMadeWith_ = parameters;
  }
  if (!levelsMadeWith_ || !sameLevels(*levelsMadeWith_, parameters)) {
    workspaces_.clear();
    levelsMadeWith_ = parameters;
  }
  const std::uint64_t key = probesKey(probes);
  auto built = workspaces_.find(key);
  if (built != workspaces_.end() && built->second.probes == probes) {
    ++reuse_.workspacesReused;
    reuse_.shellProbesReused += probes.size();
  } else {
    PackWorkspace ws;
    ws.probes = probes;
    // IfcSpace links.
    std::map<std::int32_t, std::uint32_t> counts;
    for (const Vec3f& p : ws.probes) {
      const std::int32_t s = containment_->spaceAt(p);
      if (s >= 0) ++counts[s];
    }
    for (const auto& [s, count] : counts) {
      const ModelSpace& space = model_.spaces[std::size_t(s)];
      ws.spaces.push_back({space.globalId, space.name, space.longName, count});
    }
    std::stable_sort(
        ws.spaces.begin(), ws.spaces.end(),
        [](const PackSpaceLink& a, const PackSpaceLink& b) { return a.probeCount > b.probeCount; });

    castMissingShells(probes, parameters, progress);
    ShellSamples shell;
    for (std::uint32_t p = 0; p < probes.size(); ++p) {
      const ProbeShell& one = shells_.at(positionKey(probes[p]));
      shell.points.insert(shell.points.end(), one.points.begin(), one.points.end());
      shell.triangles.insert(shell.triangles.end(), one.triangles.begin(), one.triangles.end());
      shell.probes.insert(shell.probes.end(), one.points.size(), p);
    }
    progress.update("computing levels and features", 0.0);
    const float voxels[kPackLevelCount] = {float(parameters.baseM), float(parameters.fineM),
                                           float(parameters.coarseM)};
    for (int l = 0; l < kPackLevelCount; ++l) {
      buildLevel(shell, ws.probes, model_.triangleElement, voxels[l], l != int(PackLevelId::Base),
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
    built = workspaces_.insert_or_assign(key, BuiltWorkspace{probes, std::move(ws)}).first;
    ++reuse_.workspacesBuilt;
  }
  PackWorkspace out = built->second.workspace;
  out.name = workspaceName(out.spaces, index);
  return out;
}

SitePreparation SitePreparer::prepare(const PackParameters& parameters, const Progress& progress) {
  SitePreparation out;
  const std::uint64_t raysBefore = scene_->raysCast();
  out.stages.push_back({"scene", 0.0});  // the preparer built it once
  const WorkspaceLayout& site = layout(parameters, progress);
  const PreparationReuse layoutReuse = reuse_;
  for (const StageTime& stage : layoutStages_) {
    out.stages.push_back(stage);
    if (stage.stage != "workspaces") out.raySeconds += stage.seconds;
  }
  const auto start = Clock::now();
  out.probes = site.probes;
  out.workspaceOfProbe = site.workspaceOfProbe;
  out.standingProbe = site.standingProbe;
  out.sightLinesTested = site.visibility.tested.size();
  out.sightLinesVisible = site.visibility.visibleCount();

  Pack& pack = out.pack;
  pack.formatVersion = int(kPackFormatVersion);
  pack.createdAt = utcNowFormatted("%Y-%m-%dT%H:%M:%SZ");
  pack.sourceName = std::filesystem::path(model_.path).filename().string();
  pack.sourceSha256 = model_.sha256;
  pack.origin = model_.origin;
  pack.parameters = parameters;
  for (const ModelElement& e : model_.elements)
    pack.elements.push_back({e.globalId, e.type, e.name, e.storey});
  std::vector<std::vector<Vec3f>> probesOf(std::size_t(site.workspaceCount));
  for (std::size_t i = 0; i < site.probes.positions.size(); ++i) {
    const std::int32_t w = site.workspaceOfProbe[i];
    if (w >= 0 && site.probes.status[i] == ProbeStatus::Navigable)
      probesOf[std::size_t(w)].push_back(site.probes.positions[i]);
  }
  std::vector<PackWorkspace> workspaces;
  for (std::size_t w = 0; w < probesOf.size(); ++w) {
    const double done = double(w) / double(probesOf.size());
    const Progress within =
        progressShare(progress, "casting shells and features", done, 1.0 / double(probesOf.size()));
    workspaces.push_back(buildOne(probesOf[w], parameters, w, within));
  }
  pack.workspaces = std::move(workspaces);
  reuse_.probes = layoutReuse.probes;
  reuse_.visibility = layoutReuse.visibility;
  const double shellsAndFeatures = secondsSince(start);
  out.stages.push_back({"shells", reuse_.shellSeconds});
  out.stages.push_back({"features", shellsAndFeatures - reuse_.shellSeconds});
  out.raySeconds += reuse_.shellSeconds;
  out.raysCast = scene_->raysCast() - raysBefore;
  progress.update("casting shells and features", 1.0);
  return out;
}

std::array<std::vector<Vec3f>, 2> SitePreparer::splitProbes(const std::vector<Vec3f>& probes,
                                                            const PackParameters& parameters,
                                                            const Progress& progress) {
  validate(parameters);
  reuse_ = {};
  if (probes.size() < 2)
    throw Error(ErrorCode::InvalidArgument, model_.path,
                "a workspace needs at least two probes to be split");
  // The workspace's probes as a field of their own, on the probe lattice.
  ProbeField field;
  Vec3f lo = probes.front();
  for (const Vec3f& p : probes) lo = lo.cwiseMin(p);
  std::vector<std::uint32_t> all;
  for (std::uint32_t i = 0; i < probes.size(); ++i) {
    field.positions.push_back(probes[i]);
    field.status.push_back(ProbeStatus::Navigable);
    field.lattice.push_back(
        ((probes[i] - lo) / float(parameters.probeM)).array().round().cast<int>());
    all.push_back(i);
  }
  const VisibilityGraph graph = sampleVisibility(field, all, *scene_, parameters, progress);
  PackParameters finer = parameters;
  finer.mergeVisibility = 1.0;
  finer.minWorkspaceProbes =
      std::max(2, std::min(parameters.minWorkspaceProbes, int(probes.size() / 4)));
  for (int step = 0; step < 8; ++step, finer.clusterResolution *= 2) {
    progress.update("splitting the workspace", double(step) / 8);
    const std::vector<std::int32_t> cluster =
        clusterWorkspaces(std::uint32_t(probes.size()), graph, finer);
    std::map<std::int32_t, std::size_t> sizes;
    for (std::int32_t c : cluster)
      if (c >= 0) ++sizes[c];
    if (sizes.size() < 2) continue;
    // The two largest communities; every other probe joins the one with its nearest probe.
    std::vector<std::pair<std::size_t, std::int32_t>> bySize;
    for (const auto& [c, n] : sizes) bySize.emplace_back(n, c);
    std::sort(bySize.rbegin(), bySize.rend());
    std::array<std::vector<Vec3f>, 2> parts;
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < probes.size(); ++i) {
      if (cluster[i] == bySize[0].second)
        parts[0].push_back(probes[i]);
      else if (cluster[i] == bySize[1].second)
        parts[1].push_back(probes[i]);
      else
        others.push_back(i);
    }
    const std::array<std::vector<Vec3f>, 2> seeds = parts;
    for (std::size_t i : others) {
      float best[2] = {std::numeric_limits<float>::infinity(),
                       std::numeric_limits<float>::infinity()};
      for (int k = 0; k < 2; ++k)
        for (const Vec3f& q : seeds[std::size_t(k)])
          best[k] = std::min(best[k], (q - probes[i]).squaredNorm());
      parts[best[0] <= best[1] ? 0 : 1].push_back(probes[i]);
    }
    // Keep the original probe order within each part.
    for (auto& part : parts) {
      std::vector<Vec3f> ordered;
      for (const Vec3f& p : probes)
        if (std::find(part.begin(), part.end(), p) != part.end()) ordered.push_back(p);
      part = std::move(ordered);
    }
    if (parts[0].size() < parts[1].size()) std::swap(parts[0], parts[1]);
    return parts;
  }
  return halveAcrossLongestSide(probes);
}

}  // namespace plumb
