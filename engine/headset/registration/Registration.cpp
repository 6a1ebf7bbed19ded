#include "headset/registration/Registration.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "headset/common/Error.h"
#include "headset/features/EdgeAwareDecimation.h"
#include "headset/features/Fpfh.h"
#include "headset/registration/FeatureIndex.h"
#include "headset/registration/Icp.h"
#include "headset/registration/Ransac.h"
#include "headset/registration/Scoring.h"
#include "headset/spatial/RadiusGrid.h"
#include "headset/spatial/VoxelDecimation.h"

namespace plumb {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// A stage's verified poses in one workspace and the fitness of the best.
struct StagePose : VerifiedPoses {
  double fitness = 0;
};

}  // namespace

struct RegistrationModel::Workspace {
  const PackLevel* coarse = nullptr;
  const PackLevel* fine = nullptr;
  std::unique_ptr<RadiusGrid> coarseGrid, fineGrid;
  std::unique_ptr<FeatureIndex> coarseIndex;  ///< Only for the reference coarse stage.
  std::unique_ptr<FeatureIndex> fineIndex;
};

/// A workspace's dense base level and its search grid, for one registration.
struct RegistrationModel::BaseLevel {
  PackLevel read;  ///< Filled when the level came from the file.
  const PackLevel* level = nullptr;
  std::unique_ptr<RadiusGrid> grid;
};

std::unique_ptr<RegistrationModel::BaseLevel> RegistrationModel::baseLevel(std::size_t workspace,
                                                                           float gridCellM) const {
  auto out = std::make_unique<BaseLevel>();
  const PackLevel& inMemory = pack_.workspaces[workspace].level(PackLevelId::Base);
  if (inMemory.points.empty() && file_ != nullptr) {
    out->read = file_->readLevel(workspace, PackLevelId::Base);
    out->level = &out->read;
  } else {
    out->level = &inMemory;
  }
  out->grid = std::make_unique<RadiusGrid>(out->level->points, gridCellM);
  return out;
}

std::vector<std::uint32_t> correspondenceSources(const FeatureCloud& cloud,
                                                 const RegistrationOptions& o) {
  if (o.edgeAware) {
    std::vector<std::uint32_t> edges = selectEdgePoints(cloud.surfaceVariation, o.edgeTau);
    if (edges.size() >= 16) return edges;
  }
  std::vector<std::uint32_t> all(cloud.points.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

bool usesCoarseDescriptors(const RegistrationOptions& options) {
  return options.coarseStage && !options.coarseFromFineFeatures;
}

PackLoad registrationPackLoad(const RegistrationOptions& options) {
  PackLoad load;
  load.baseLevel = false;
  load.elements = false;
  load.coarseFeatures = usesCoarseDescriptors(options);
  return load;
}

Eigen::Matrix4f levelFromWorld() {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return m;
}

Eigen::Matrix4f packFromLevelled(const Eigen::Matrix4d& T_bim_from_world, const Vec3d& packOrigin) {
  Eigen::Matrix4d packFromBim = Eigen::Matrix4d::Identity();
  packFromBim.topRightCorner<3, 1>() = -packOrigin;
  return (packFromBim * T_bim_from_world * levelFromWorld().cast<double>().inverse()).cast<float>();
}

Eigen::Matrix4d bimFromWorld(const Eigen::Matrix4f& packFromLevelled, const Vec3d& packOrigin) {
  Eigen::Matrix4d bimFromPack = Eigen::Matrix4d::Identity();
  bimFromPack.topRightCorner<3, 1>() = packOrigin;
  return bimFromPack * packFromLevelled.cast<double>() * levelFromWorld().cast<double>();
}

ScoreDistances scoreDistances(const RegistrationOptions& options, float baseM) {
  ScoreDistances d;
  d.fit = options.inlierFactor * baseM;
  d.tight = options.icpRadiusFactors.empty() ? d.fit : options.icpRadiusFactors.back() * baseM;
  return d;
}

const char* registrationStatusName(RegistrationStatus status) {
  switch (status) {
    case RegistrationStatus::Registered:
      return "registered";
    case RegistrationStatus::Ambiguous:
      return "ambiguous";
    case RegistrationStatus::Failed:
      return "failed";
  }
  return "failed";
}

PreparedScan prepareScan(const std::vector<Vec3f>& points, const std::vector<Vec3f>& viewpoints,
                         const PackParameters& parameters, const RegistrationOptions& options) {
  const auto start = Clock::now();
  if (points.size() != viewpoints.size())
    throw Error(ErrorCode::InvalidArgument, {}, "one viewpoint per scan point is needed");
  const Eigen::Matrix4f level = levelFromWorld();
  std::vector<Vec3f> p(points.size()), v(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    p[i] = transformPoint(level, points[i]);
    v[i] = transformPoint(level, viewpoints[i]);
  }
  PreparedScan scan;
  scan.inputPoints = points.size();
  // The base level serves only as ICP source and for scoring: no normals needed.
  scan.base = buildFeatureCloud(p, v, float(parameters.baseM), parameters, CloudContent::Points);
  scan.fine =
      buildFeatureCloud(p, v, float(parameters.fineM), parameters, CloudContent::NormalsAndFpfh);
  scan.coarse = buildFeatureCloud(
      p, v, float(parameters.coarseM), parameters,
      usesCoarseDescriptors(options) ? CloudContent::NormalsAndFpfh : CloudContent::Points);
  scan.seconds = secondsSince(start);
  return scan;
}

RegistrationModel::RegistrationModel(const Pack& pack, const RegistrationOptions& options,
                                     const PackFile* file)
    : pack_(pack), file_(file) {
  const auto start = Clock::now();
  workspaces_.resize(pack.workspaces.size());
  const bool coarseDescriptorsUsed = usesCoarseDescriptors(options);
  // One projection per level of the pack's descriptors, shared by every workspace's index.
  std::vector<const QuantizedFpfh*> fineDescriptors, coarseDescriptors;
  for (const PackWorkspace& ws : pack.workspaces) {
    fineDescriptors.push_back(&ws.level(PackLevelId::Fine).fpfh);
    coarseDescriptors.push_back(&ws.level(PackLevelId::Coarse).fpfh);
    const bool coarseMissing = coarseDescriptorsUsed &&
                               ws.level(PackLevelId::Coarse).fpfh.empty() &&
                               !ws.level(PackLevelId::Coarse).points.empty();
    if (ws.level(PackLevelId::Fine).fpfh.empty() != ws.level(PackLevelId::Fine).points.empty() ||
        coarseMissing) {
      throw Error(ErrorCode::InvalidArgument, {},
                  "workspace '" + ws.name + "' lacks the descriptors registration needs");
    }
  }
  const FeatureProjection fineAxes = principalAxes(fineDescriptors, options.featureDimensions);
  const FeatureProjection coarseAxes =
      coarseDescriptorsUsed ? principalAxes(coarseDescriptors, options.featureDimensions)
                            : FeatureProjection{};
  tbb::parallel_for(std::size_t(0), pack.workspaces.size(), [&](std::size_t w) {
    const PackWorkspace& ws = pack.workspaces[w];
    auto out = std::make_unique<Workspace>();
    out->coarse = &ws.level(PackLevelId::Coarse);
    out->fine = &ws.level(PackLevelId::Fine);
    out->coarseGrid = std::make_unique<RadiusGrid>(out->coarse->points,
                                                   options.inlierFactor * out->coarse->voxelM);
    out->fineGrid =
        std::make_unique<RadiusGrid>(out->fine->points, options.inlierFactor * out->fine->voxelM);
    if (coarseDescriptorsUsed)
      out->coarseIndex = std::make_unique<FeatureIndex>(
          std::vector<const QuantizedFpfh*>{&out->coarse->fpfh}, coarseAxes, options.featureRerank);
    out->fineIndex = std::make_unique<FeatureIndex>(
        std::vector<const QuantizedFpfh*>{&out->fine->fpfh}, fineAxes, options.featureRerank);
    workspaces_[w] = std::move(out);
  });
  buildSeconds_ = secondsSince(start);
}

RegistrationModel::~RegistrationModel() = default;

namespace {

/// Scan descriptors ready to search every workspace's index of one level (they share one
/// projection): the rows `sources` of `scan`.
struct ScanQueries {
  std::vector<std::uint32_t> sources;
  std::vector<FeatureIndex::Query> queries;
};
ScanQueries prepareQueries(const FeatureCloud& scan, std::vector<std::uint32_t> sources,
                           const FeatureIndex& anyIndex) {
  ScanQueries out;
  out.sources = std::move(sources);
  out.queries.reserve(out.sources.size());
  for (std::uint32_t s : out.sources)
    out.queries.push_back(anyIndex.prepare(&scan.fpfh[std::size_t(s) * kFpfhBins]));
  return out;
}

/// The queries at `positions` of `all`.
ScanQueries selectQueries(const ScanQueries& all, const std::vector<std::uint32_t>& positions) {
  ScanQueries out;
  for (std::uint32_t k : positions) {
    out.sources.push_back(all.sources[k]);
    out.queries.push_back(all.queries[k]);
  }
  return out;
}

/// Correspondences of the scan rows to their nearest descriptor in one workspace.
std::vector<Correspondence> matchInto(const ScanQueries& scan, const FeatureIndex& index,
                                      const RegistrationOptions& o) {
  std::vector<Correspondence> out;
  out.reserve(scan.sources.size());
  std::vector<FeatureIndex::Hit> hits;
  for (std::size_t i = 0; i < scan.sources.size(); ++i) {
    index.nearest(scan.queries[i], 1, o.featureSearchEpsilon, hits);
    if (!hits.empty()) out.push_back({scan.sources[i], hits.front().index});
  }
  return out;
}

/// One RANSAC stage of one workspace: RANSAC on its correspondences, its `verified` leading
/// hypotheses judged on `verifyPoints`, and the winner's fitness: the share of `fitnessPoints`
/// (scan points) with a point of `grid` within `fitnessDistanceM`.
StagePose runStage(const FeatureCloud& scan, const std::vector<Correspondence>& matches,
                   const PackLevel& level, const std::vector<Vec3f>& fitnessPoints,
                   const std::vector<Vec3f>& verifyPoints, const RadiusGrid& grid,
                   float fitnessDistanceM, int iterations, int verified,
                   const RegistrationOptions& o, std::uint64_t seed) {
  if (level.points.empty() || matches.size() < 2) return {};
  RansacOptions ro;
  ro.iterations = iterations;
  ro.inlierDistanceM = o.inlierFactor * level.voxelM;
  ro.seed = seed;
  const RansacResult ransac =
      ransacYaw(scan.points, scan.normals, level.points, level.normals, matches, ro);
  if (ransac.best.inliers == 0) return {};
  StagePose out{verifyHypotheses(ransac, scan.points, level.points, matches, verifyPoints, grid,
                                 fitnessDistanceM, verified, ro)};
  out.fitness = shareWithin(fitnessPoints, out.best.matrix(), grid, fitnessDistanceM);
  return out;
}

/// The share of `room` (model points) near the headset that the scan shows in `pose`, and its
/// harmonic mean with `fitness`: the two-sided ranking of a stage's candidates (a partial match
/// to a larger or emptier room explains the scan, but the scan does not explain that room).
std::pair<double, double> twoSided(double fitness, const YawPose& pose,
                                   const std::vector<Vec3f>& room, const RadiusGrid& scanGrid,
                                   const Vec3f& scanCentre, float gateM, float distanceM) {
  if (fitness <= 0) return {0.0, 0.0};
  const Eigen::Matrix4f toScan = pose.matrix().inverse();
  std::vector<Vec3f> moved(room.size());
  for (std::size_t i = 0; i < moved.size(); ++i) moved[i] = transformPoint(toScan, room[i]);
  const double coverage = coverageOf(moved, scanGrid, scanCentre, gateM, distanceM);
  return {coverage, harmonicMean(fitness, coverage)};
}

}  // namespace

RegistrationResult RegistrationModel::registerScan(const PreparedScan& scan,
                                                   const RegistrationOptions& o,
                                                   const Progress& progress) const {
  RegistrationResult result;
  const auto start = Clock::now();
  const std::size_t count = workspaces_.size();
  if (count == 0 || scan.coarse.points.empty()) {
    result.reason = "the scan or the pack is empty";
    return result;
  }
  const std::vector<std::uint32_t> coarseSources = usesCoarseDescriptors(o)
                                                       ? correspondenceSources(scan.coarse, o)
                                                       : std::vector<std::uint32_t>{};
  const std::vector<std::uint32_t> fineSources = correspondenceSources(scan.fine, o);
  // Coarse keypoints: the fine edge points thinned to one per coarse voxel, described with the
  // fine features (the coarse-level descriptors of a partial scan, 1.5 m wide, do not match the
  // whole room's). Positions in fineSources.
  std::vector<std::uint32_t> coarseKeypoints;
  {
    std::vector<Vec3f> points;
    for (std::uint32_t i : fineSources) points.push_back(scan.fine.points[i]);
    coarseKeypoints = voxelDecimate(points, scan.coarse.voxelM);
    const std::size_t cap = std::size_t(std::max(16, o.coarseKeypoints));
    if (coarseKeypoints.size() > cap) {
      std::vector<std::uint32_t> kept;
      for (std::size_t k = 0; k < cap; ++k)
        kept.push_back(coarseKeypoints[k * coarseKeypoints.size() / cap]);
      coarseKeypoints.swap(kept);
    }
  }

  // Coarse stage: every workspace, as a structural filter.
  std::vector<RegistrationCandidate> candidates(count);
  std::vector<StagePose> coarse(count), fine(count);
  progress.update("coarse search", 0.0);
  std::vector<std::size_t> toFine;
  if (usesCoarseDescriptors(o) && !workspaces_.front()->coarseIndex) {
    throw Error(ErrorCode::InvalidArgument, {},
                "the coarse-level descriptors were not indexed: build the model with the same "
                "options");
  }
  // The sweep centre (the headset's first position) in the levelled scan frame.
  const Vec3f scanCentre = transformPoint(levelFromWorld(), Vec3f::Zero());
  // Each scan descriptor is projected once for every workspace's index.
  const FeatureIndex& anyFineIndex = *workspaces_.front()->fineIndex;
  const ScanQueries fineQueries = prepareQueries(scan.fine, fineSources, anyFineIndex);
  const ScanQueries keypointQueries = o.coarseStage && o.coarseFromFineFeatures
                                          ? selectQueries(fineQueries, coarseKeypoints)
                                          : ScanQueries{};
  const ScanQueries coarseQueries =
      usesCoarseDescriptors(o)
          ? prepareQueries(scan.coarse, coarseSources, *workspaces_.front()->coarseIndex)
          : ScanQueries{};
  const std::vector<Vec3f> coarseVerify = stridedSubset(scan.coarse.points, o.verifyPoints);
  const std::vector<Vec3f> fineVerify = stridedSubset(scan.fine.points, o.verifyPoints);
  if (o.coarseStage) {
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t w) {
      const Workspace& ws = *workspaces_[w];
      const float coarseDistance = o.inlierFactor * ws.coarse->voxelM;
      if (o.coarseFromFineFeatures) {
        coarse[w] = runStage(scan.fine, matchInto(keypointQueries, *ws.fineIndex, o), *ws.fine,
                             scan.coarse.points, coarseVerify, *ws.coarseGrid, coarseDistance,
                             o.coarseIterations, o.coarseVerified, o, o.seed + 2 * w);
      } else {
        coarse[w] = runStage(scan.coarse, matchInto(coarseQueries, *ws.coarseIndex, o), *ws.coarse,
                             scan.coarse.points, coarseVerify, *ws.coarseGrid, coarseDistance,
                             o.coarseIterations, o.coarseVerified, o, o.seed + 2 * w);
      }
    });
    for (std::size_t w = 0; w < count; ++w) candidates[w] = {int(w), coarse[w].fitness, -1};
    std::vector<std::size_t> order(count);
    for (std::size_t w = 0; w < count; ++w) order[w] = w;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return coarse[a].fitness > coarse[b].fitness;
    });
    order.resize(std::min(count, std::size_t(std::max(1, o.fineCandidates))));
    toFine = order;
  } else {
    for (std::size_t w = 0; w < count; ++w) {
      candidates[w] = {int(w), 0, -1};
      toFine.push_back(w);
    }
  }
  result.stages.push_back({"coarse", secondsSince(start)});
  progress.update("precision search", 0.0);

  const auto fineStart = Clock::now();

  // Candidates are ranked two-sided, as the final score does.
  const float fineDistance = o.inlierFactor * float(pack_.parameters.fineM);
  const RadiusGrid scanFineGrid(scan.fine.points, fineDistance);
  tbb::parallel_for(std::size_t(0), toFine.size(), [&](std::size_t k) {
    const std::size_t w = toFine[k];
    const Workspace& ws = *workspaces_[w];
    fine[w] = runStage(scan.fine, matchInto(fineQueries, *ws.fineIndex, o), *ws.fine,
                       scan.fine.points, fineVerify, *ws.fineGrid, fineDistance, o.fineIterations,
                       o.fineVerified, o, o.seed + 2 * w + 1);
    RegistrationCandidate& c = candidates[w];
    c.fineFitness = fine[w].fitness;
    std::tie(c.fineCoverage, c.fineScore) =
        twoSided(c.fineFitness, fine[w].best, ws.fine->points, scanFineGrid, scanCentre,
                 o.coverageGateM, fineDistance);
  });
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    if (a.fineScore != b.fineScore) return a.fineScore > b.fineScore;
    return a.fineFitness != b.fineFitness ? a.fineFitness > b.fineFitness
                                          : a.coarseFitness > b.coarseFitness;
  });
  result.stages.push_back({"fine", secondsSince(fineStart)});
  result.candidates = candidates;

  // ICP on the best candidate and on its two possible runner-ups.
  progress.update("refining", 0.0);
  const auto icpStart = Clock::now();
  IcpOptions icp;
  const float baseM = float(pack_.parameters.baseM);
  for (float f : o.icpRadiusFactors) icp.phases.push_back({f * baseM, o.icpIterationsPerPhase});
  const ScoreDistances distances = scoreDistances(o, baseM);
  const float fitDistance = distances.fit;
  const float tightDistance = distances.tight;
  // Scores use a strided subset of the base scan (their sampling error stays under 1 %).
  const std::vector<Vec3f> scoreSource = stridedSubset(scan.base.points, o.scoreSourcePoints);
  const std::vector<Vec3f> icpSource = stridedSubset(scan.fine.points, o.icpSourcePoints);
  struct Refined {
    int workspace = -1;
    Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
    double fitness = 0, rmse = 0, tightFitness = 0, coverage = 0, score = 0;
  };
  // The dense base level of each workspace that is refined: read (when it is not in memory)
  // and gridded once per registration, before the refinements that share it.
  std::vector<std::unique_ptr<BaseLevel>> bases(count);
  // The whole base scan, gridded once in its own frame, answers whether the scan shows a
  // model point.
  const RadiusGrid scanBaseGrid(scan.base.points, tightDistance);
  SightLineOptions sightLines;  // stepped and blocked at the base spacing
  sightLines.stepM = sightLines.radiusM = baseM;
  const auto scoreAt = [&](int w, const Eigen::Matrix4f& pose) {
    Refined r;
    r.workspace = w;
    const BaseLevel& base = *bases[std::size_t(w)];
    r.pose = pose;
    const Fitness fit = fitnessOf(scoreSource, r.pose, *base.grid, fitDistance, tightDistance);
    r.fitness = fit.share;
    r.rmse = fit.rmse;
    // The score that decides between candidates is two-sided and tight: the scan must lie on
    // the model (within the last ICP radius) and the model around the headset must be seen.
    r.tightFitness = fit.tightShare;
    r.coverage = visibleCoverage(SurfaceCloud{base.level->points, base.level->normals, *base.grid},
                                 scanBaseGrid, r.pose.inverse(), transformPoint(r.pose, scanCentre),
                                 o.coverageGateM, tightDistance, o.coverageSamples, sightLines);
    r.score = harmonicMean(r.tightFitness, r.coverage);
    return r;
  };
  const auto refine = [&](int w, const YawPose& start) {
    const Workspace& ws = *workspaces_[std::size_t(w)];
    const BaseLevel& base = *bases[std::size_t(w)];
    // Candidates are refined from a strided subset of the fine scan (a few thousand points
    // fix six unknowns well); wide phases pair it with the fine model, the narrow ones with the
    // dense base model. The winner is polished afterwards with the whole base scan.
    IcpOptions wide, narrow;
    wide.convergence = narrow.convergence = o.icpConvergence;
    for (const IcpPhase& phase : icp.phases)
      (phase.radiusM > 2.0f * baseM ? wide : narrow).phases.push_back(phase);
    Eigen::Matrix4f pose = start.matrix();
    if (!wide.phases.empty())
      pose = icpPointToPlane(icpSource, ws.fine->points, ws.fine->normals, *ws.fineGrid, pose, wide)
                 .transform;
    if (!narrow.phases.empty())
      pose = icpPointToPlane(icpSource, base.level->points, base.level->normals, *base.grid, pose,
                             narrow)
                 .transform;
    return scoreAt(w, pose);
  };
  if (candidates.front().fineFitness <= 0) {
    result.reason = "no workspace matched the scan";
    result.stages.push_back({"icp", secondsSince(icpStart)});
    result.totalSeconds = secondsSince(start);
    return result;
  }
  // The leading candidates are refined and judged by score; the runner-up is the best of the
  // other rooms or a distinct pose in the winner's room.
  // Refinements are independent of each other: they run side by side, each collected in its
  // own slot so the result does not depend on the thread count.
  std::vector<std::size_t> leaders;
  for (std::size_t k = 0; k < candidates.size() && int(k) < o.refinedCandidates; ++k) {
    if (candidates[k].fineFitness <= 0) break;
    leaders.push_back(k);
  }
  std::vector<Refined> refined(leaders.size());
  tbb::parallel_for(std::size_t(0), leaders.size(), [&](std::size_t i) {
    const int w = candidates[leaders[i]].workspace;
    bases[std::size_t(w)] = baseLevel(std::size_t(w), fitDistance);
    refined[i] = refine(w, fine[std::size_t(w)].best);
  });
  std::stable_sort(refined.begin(), refined.end(),
                   [](const Refined& x, const Refined& y) { return x.score > y.score; });
  const Refined leader = refined.front();

  // The other poses worth a look in the leader's room: RANSAC's best distinct pose there, and
  // the leader turned about the room's centre.
  struct Alternative {
    YawPose start;
    bool fromRansac = false;
  };
  std::vector<Alternative> alternatives;
  const StagePose& winner = fine[std::size_t(leader.workspace)];
  if (winner.hasRunnerUp) alternatives.push_back({winner.runnerUp, true});
  {
    const PackWorkspace& room = pack_.workspaces[std::size_t(leader.workspace)];
    const Vec3f centre = 0.5f * (room.boundsMin + room.boundsMax);
    // Quarter turns only matter for a room about as wide as it is deep.
    const Vec3f extent = room.boundsMax - room.boundsMin;
    const bool squarish =
        std::min(extent.x(), extent.y()) > 0.8f * std::max(extent.x(), extent.y());
    // Turned about the room's centre: the leader, and RANSAC's other pose (which may prove the
    // better one once refined, and then its turns are the ones that could tie with it).
    std::vector<Eigen::Matrix4f> turnedFrom = {leader.pose};
    if (winner.hasRunnerUp) turnedFrom.push_back(winner.runnerUp.matrix());
    for (const Eigen::Matrix4f& from : turnedFrom) {
      for (int quarter = 1; quarter <= 3; ++quarter) {
        if (quarter != 2 && !squarish) continue;
        Eigen::Matrix4f turn = Eigen::Matrix4f::Identity();
        turn.topLeftCorner<3, 3>() =
            Eigen::AngleAxisf(float(quarter) * 1.5707963f, Vec3f::UnitZ()).toRotationMatrix();
        turn.topRightCorner<3, 1>() = centre - turn.topLeftCorner<3, 3>() * centre;
        const Eigen::Matrix4f startPose = turn * from;
        YawPose start;
        start.yawRad = std::atan2(startPose(1, 0), startPose(0, 0));
        start.translation = startPose.topRightCorner<3, 1>();
        alternatives.push_back({start, false});
      }
    }
  }
  // A turned start that explains less than half of what the leader explains within the widest
  // ICP radius cannot tie with it after ICP (a symmetric room's turned pose explains nearly as
  // much); only the others are refined.
  const Workspace& leaderRoom = *workspaces_[std::size_t(leader.workspace)];
  const std::vector<Vec3f> screenSource = stridedSubset(scan.fine.points, o.screenSourcePoints);
  const float screenDistance =
      o.icpRadiusFactors.empty() ? fitDistance : o.icpRadiusFactors.front() * baseM;
  const double leaderShare =
      shareWithin(screenSource, leader.pose, *leaderRoom.fineGrid, screenDistance);
  std::vector<const Alternative*> worthRefining;
  for (const Alternative& alternative : alternatives) {
    if (alternative.fromRansac) {  // matched by features on its own: always refined
      worthRefining.push_back(&alternative);
      continue;
    }
    const double share =
        shareWithin(screenSource, alternative.start.matrix(), *leaderRoom.fineGrid, screenDistance);
    if (share >= 0.5 * leaderShare) worthRefining.push_back(&alternative);
  }

  // Then, side by side: the polish of the leader (its narrow phases again with the whole base
  // scan) and the alternatives (a room that looks the same turned, an empty rectangle or a
  // square hall, must not come out confident).
  std::vector<std::function<Refined()>> tasks;
  tasks.push_back([&] {
    IcpOptions narrow;
    narrow.convergence = o.icpConvergence;
    for (const IcpPhase& phase : icp.phases)
      if (phase.radiusM <= 2.0f * baseM)
        narrow.phases.push_back({phase.radiusM, o.polishIterationsPerPhase});
    const std::vector<Vec3f> polishSource = stridedSubset(scan.base.points, o.polishSourcePoints);
    const BaseLevel& base = *bases[std::size_t(leader.workspace)];
    return scoreAt(leader.workspace,
                   icpPointToPlane(polishSource, base.level->points, base.level->normals,
                                   *base.grid, leader.pose, narrow)
                       .transform);
  });
  for (const Alternative* alternative : worthRefining)
    tasks.push_back([&, alternative] { return refine(leader.workspace, alternative->start); });
  std::vector<Refined> outcomes(tasks.size());
  tbb::parallel_for(std::size_t(0), tasks.size(), [&](std::size_t i) { outcomes[i] = tasks[i](); });

  Refined best = outcomes[0];
  Refined runner;
  std::string runnerKind;
  if (refined.size() > 1) {
    runner = refined[1];
    runnerKind = "other room";
  }
  // RANSAC's other pose may turn out the better one once refined.
  if (!worthRefining.empty() && worthRefining.front()->fromRansac && outcomes[1].score > best.score)
    std::swap(outcomes[1], best);
  for (std::size_t i = 1; i < outcomes.size(); ++i) {
    const Eigen::Matrix4f delta = best.pose.inverse() * outcomes[i].pose;
    const bool distinctPose =
        delta.topRightCorner<3, 1>().norm() > 0.25 ||
        Eigen::AngleAxisf(Eigen::Matrix3f(delta.topLeftCorner<3, 3>())).angle() > 0.1;
    if (distinctPose && outcomes[i].score > runner.score) {
      runner = outcomes[i];
      runnerKind = "same room";
    }
  }
  result.stages.push_back({"icp", secondsSince(icpStart)});

  result.workspace = best.workspace;
  result.workspaceName = pack_.workspaces[std::size_t(best.workspace)].name;
  result.T_bim_from_world = bimFromWorld(best.pose, pack_.origin);
  result.fitness = best.fitness;
  result.inlierRmse = best.rmse;
  result.runnerUpKind = runnerKind;
  result.runnerUpWorkspace = runner.workspace;
  result.runnerUpFitness = runner.fitness;
  result.score = best.score;
  result.coverage = best.coverage;
  result.runnerUpScore = runner.score;
  result.margin = best.score > 0 ? (best.score - runner.score) / best.score : 0.0;
  if (best.fitness < o.minFitness || best.score < o.minScore) {
    result.status = RegistrationStatus::Failed;
    result.reason = "the best pose explains too little of the scan";
  } else if (result.margin < o.minMargin) {
    result.status = RegistrationStatus::Ambiguous;
    result.reason =
        runnerKind == "same room"
            ? "another pose in the same room fits nearly as well (symmetric or featureless room)"
            : "another room fits nearly as well";
  } else {
    result.status = RegistrationStatus::Registered;
  }
  result.totalSeconds = secondsSince(start);
  return result;
}

}  // namespace plumb
