#include "headset/registration/SearchStages.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <tuple>

#include "headset/common/Error.h"
#include "headset/features/Fpfh.h"
#include "headset/registration/RegistrationFrames.h"
#include "headset/registration/Scoring.h"
#include "headset/spatial/VoxelDecimation.h"

namespace plumb {
namespace {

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

/// Coarse keypoints: the fine correspondence sources thinned to one per coarse voxel, at most
/// options.coarseKeypoints of them (the coarse-level descriptors of a partial scan, 1.5 m wide,
/// do not match the whole room's). Positions in `fineSources`.
std::vector<std::uint32_t> coarseKeypoints(const PreparedScan& scan,
                                           const std::vector<std::uint32_t>& fineSources,
                                           const RegistrationOptions& o) {
  std::vector<Vec3f> points;
  for (std::uint32_t i : fineSources) points.push_back(scan.fine.points[i]);
  std::vector<std::uint32_t> keypoints = voxelDecimate(points, scan.coarse.voxelM);
  const std::size_t cap = std::size_t(std::max(16, o.coarseKeypoints));
  if (keypoints.size() <= cap) return keypoints;
  std::vector<std::uint32_t> kept;
  for (std::size_t k = 0; k < cap; ++k) kept.push_back(keypoints[k * keypoints.size() / cap]);
  return kept;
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

/// How one RANSAC stage judges its hypotheses in a workspace.
struct StageJudge {
  const std::vector<Vec3f>&
      fitnessPoints;                       ///< Scan points whose share on the model is the fitness.
  const std::vector<Vec3f>& verifyPoints;  ///< Scan points that judge RANSAC's hypotheses.
  const RadiusGrid& grid;                  ///< Over the workspace's level.
  float distanceM;                         ///< Within it a scan point is on the model.
  int iterations;
  int verified;  ///< Leading hypotheses judged.
};

/// One RANSAC stage of one workspace: RANSAC on its correspondences, its leading hypotheses
/// judged on the verify points, and the winner's fitness.
StagePose runStage(const FeatureCloud& scan, const std::vector<Correspondence>& matches,
                   const PackLevel& level, const StageJudge& judge, const Vec3f& headset,
                   const RegistrationOptions& o, std::uint64_t seed) {
  if (level.points.empty() || matches.size() < 2) return {};
  RansacOptions ro;
  ro.iterations = judge.iterations;
  ro.inlierDistanceM = o.inlierFactor * level.voxelM;
  ro.distinct = o.distinctPose;
  ro.headset = headset;
  ro.seed = seed;
  const RansacResult ransac =
      ransacYaw(scan.points, scan.normals, level.points, level.normals, matches, ro);
  if (ransac.best.inliers == 0) return {};
  StagePose out{verifyHypotheses(ransac, scan.points, level.points, matches, judge.verifyPoints,
                                 judge.grid, judge.distanceM, judge.verified, ro)};
  out.fitness = shareWithin(judge.fitnessPoints, out.best.matrix(), judge.grid, judge.distanceM);
  return out;
}

/// The share of `room` (model points) near the headset that the scan shows in `pose`, and its
/// harmonic mean with `fitness`: the two-sided ranking of a stage's candidates (a partial match
/// to a larger or emptier room explains the scan, but the scan does not explain that room).
std::pair<double, double> twoSided(double fitness, const YawPose& pose,
                                   const std::vector<Vec3f>& room, const RadiusGrid& scanGrid,
                                   const Vec3f& sensor, float gateM, float distanceM) {
  if (fitness <= 0) return {0.0, 0.0};
  const Eigen::Matrix4f toScan = pose.matrix().inverse();
  std::vector<Vec3f> moved(room.size());
  for (std::size_t i = 0; i < moved.size(); ++i) moved[i] = transformPoint(toScan, room[i]);
  const double coverage = coverageOf(moved, scanGrid, sensor, gateM, distanceM);
  return {coverage, harmonicMean(fitness, coverage)};
}

}  // namespace

SearchInput prepareSearch(const PreparedScan& scan,
                          const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                          const RegistrationOptions& o) {
  if (usesCoarseDescriptors(o) && !workspaces.front()->coarseIndex) {
    throw Error(ErrorCode::InvalidArgument, {},
                "the coarse-level descriptors were not indexed: build the model with the same "
                "options");
  }
  SearchInput in;
  const std::vector<std::uint32_t> fineSources = correspondenceSources(scan.fine, o);
  const std::vector<std::uint32_t> keypoints = coarseKeypoints(scan, fineSources, o);
  // Each scan descriptor is projected once for every workspace's index.
  in.fine = prepareQueries(scan.fine, fineSources, *workspaces.front()->fineIndex);
  if (o.coarseStage && o.coarseFromFineFeatures) in.keypoints = selectQueries(in.fine, keypoints);
  if (usesCoarseDescriptors(o))
    in.coarse = prepareQueries(scan.coarse, correspondenceSources(scan.coarse, o),
                               *workspaces.front()->coarseIndex);
  in.coarseVerify = stridedSubset(scan.coarse.points, o.verifyPoints);
  in.fineVerify = stridedSubset(scan.fine.points, o.verifyPoints);
  // The scan frame's origin is where the headset was.
  in.sensor = Vec3f::Zero();
  return in;
}

CoarseStageResult coarseStage(const PreparedScan& scan, const SearchInput& in,
                              const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                              const RegistrationOptions& o) {
  const std::size_t count = workspaces.size();
  CoarseStageResult out;
  out.fitness.assign(count, 0.0);
  if (!o.coarseStage) {
    for (std::size_t w = 0; w < count; ++w)
      if (o.prior.allows(int(w))) out.shortlist.push_back(w);
    return out;
  }
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t w) {
    if (!o.prior.allows(int(w))) return;  // not searched: fitness 0
    const WorkspaceIndex& ws = *workspaces[w];
    const StageJudge judge{scan.coarse.points, in.coarseVerify,
                           *ws.coarseGrid,     o.inlierFactor * ws.coarse->voxelM,
                           o.coarseIterations, o.coarseVerified};
    const std::uint64_t seed = o.seed + 2 * w;
    out.fitness[w] = o.coarseFromFineFeatures
                         ? runStage(scan.fine, matchInto(in.keypoints, *ws.fineIndex, o), *ws.fine,
                                    judge, in.sensor, o, seed)
                               .fitness
                         : runStage(scan.coarse, matchInto(in.coarse, *ws.coarseIndex, o),
                                    *ws.coarse, judge, in.sensor, o, seed)
                               .fitness;
  });
  std::vector<std::size_t> order;
  for (std::size_t w = 0; w < count; ++w)
    if (o.prior.allows(int(w))) order.push_back(w);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return out.fitness[a] > out.fitness[b]; });
  order.resize(std::min(order.size(), std::size_t(std::max(1, o.fineCandidates))));
  out.shortlist = order;
  return out;
}

PrecisionStageResult precisionStage(const PreparedScan& scan, const SearchInput& in,
                                    const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                                    const CoarseStageResult& coarse, float fineVoxelM,
                                    const RegistrationOptions& o) {
  const std::size_t count = workspaces.size();
  PrecisionStageResult out;
  out.poses.resize(count);
  out.candidates.resize(count);
  for (std::size_t w = 0; w < count; ++w) out.candidates[w] = {int(w), coarse.fitness[w], -1};
  // Candidates are ranked two-sided, as the final score does.
  const float fineDistance = o.inlierFactor * fineVoxelM;
  const RadiusGrid scanFineGrid(scan.fine.points, fineDistance);
  tbb::parallel_for(std::size_t(0), coarse.shortlist.size(), [&](std::size_t k) {
    const std::size_t w = coarse.shortlist[k];
    const WorkspaceIndex& ws = *workspaces[w];
    const StageJudge judge{scan.fine.points, in.fineVerify,    *ws.fineGrid,
                           fineDistance,     o.fineIterations, o.fineVerified};
    out.poses[w] = runStage(scan.fine, matchInto(in.fine, *ws.fineIndex, o), *ws.fine, judge,
                            in.sensor, o, o.seed + 2 * w + 1);
    RegistrationCandidate& c = out.candidates[w];
    c.fineFitness = out.poses[w].fitness;
    std::tie(c.fineCoverage, c.fineScore) =
        twoSided(c.fineFitness, out.poses[w].best, ws.fine->points, scanFineGrid, in.sensor,
                 o.coverageGateM, fineDistance);
  });
  std::stable_sort(out.candidates.begin(), out.candidates.end(), [](const auto& a, const auto& b) {
    if (a.fineScore != b.fineScore) return a.fineScore > b.fineScore;
    return a.fineFitness != b.fineFitness ? a.fineFitness > b.fineFitness
                                          : a.coarseFitness > b.coarseFitness;
  });
  return out;
}

}  // namespace plumb
