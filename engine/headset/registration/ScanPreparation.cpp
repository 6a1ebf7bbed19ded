#include "headset/registration/ScanPreparation.h"

#include <chrono>

#include "headset/capture/CaptureGuidance.h"
#include "headset/common/Error.h"
#include "headset/features/EdgeAwareDecimation.h"
#include "headset/registration/RegistrationFrames.h"
#include "headset/registration/Scoring.h"

namespace plumb {

bool usesCoarseDescriptors(const RegistrationOptions& options) {
  return options.coarseStage && !options.coarseFromFineFeatures;
}

std::vector<std::uint32_t> correspondenceSources(const FeatureCloud& cloud,
                                                 const RegistrationOptions& o) {
  if (o.edgeAware) {
    std::vector<std::uint32_t> edges = selectEdgePoints(cloud.surfaceVariation, o.edgeTau);
    if (int(edges.size()) >= o.minEdgePoints) return edges;
  }
  std::vector<std::uint32_t> all(cloud.points.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

Vec3d meanViewpoint(const std::vector<Vec3f>& viewpoints) {
  Vec3d sum = Vec3d::Zero();
  for (const Vec3f& v : viewpoints) sum += v.cast<double>();
  return viewpoints.empty() ? sum : Vec3d(sum / double(viewpoints.size()));
}

PreparedScan prepareScan(const FusedScan& fused, const PackParameters& parameters,
                         const RegistrationOptions& options) {
  const std::vector<Vec3f>& points = fused.points;
  const std::vector<Vec3f>& viewpoints = fused.viewpoints;
  const auto start = std::chrono::steady_clock::now();
  const WorkTally workBefore = workSoFar();
  if (points.size() != viewpoints.size())
    throw Error(ErrorCode::InvalidArgument, {}, "one viewpoint per scan point is needed");
  PreparedScan scan;
  scan.headsetWorld = meanViewpoint(viewpoints);
  scan.scanFromWorld = scanFrameAt(scan.headsetWorld, fused.firstGazeHeadingDeg);
  // In double: the world origin may be tens of metres away.
  const auto toScan = [&](const Vec3f& q) -> Vec3f {
    return (scan.scanFromWorld * q.cast<double>().homogeneous()).head<3>().cast<float>();
  };
  std::vector<Vec3f> p(points.size()), v(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    p[i] = toScan(points[i]);
    v[i] = toScan(viewpoints[i]);
  }
  scan.inputPoints = points.size();
  scan.captureGuidance = captureGuidance(fused);
  // The base level serves only as ICP source and for scoring: no normals needed.
  scan.base = buildFeatureCloud(p, v, float(parameters.baseM), parameters, CloudContent::Points);
  // A search near a pose prior needs no descriptors (PriorSearch.h).
  scan.fine =
      buildFeatureCloud(p, v, float(parameters.fineM), parameters,
                        options.prior.pose ? CloudContent::Normals : CloudContent::NormalsAndFpfh);
  scan.structure = planStructure(scan.fine.normals);
  scan.coarse = buildFeatureCloud(
      p, v, float(parameters.coarseM), parameters,
      usesCoarseDescriptors(options) ? CloudContent::NormalsAndFpfh : CloudContent::Points);
  scan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  scan.work = workSoFar() - workBefore;
  return scan;
}

}  // namespace plumb
