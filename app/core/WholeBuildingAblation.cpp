#include "core/WholeBuildingAblation.h"

#include <algorithm>

#include "headset/features/Fpfh.h"
#include "headset/registration/FeatureIndex.h"
#include "headset/registration/Icp.h"
#include "headset/registration/Ransac.h"
#include "headset/registration/Scoring.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {

struct WholeBuildingRegistration::Impl {
  const Pack& pack;
  const PackFile* file;
  RegistrationOptions options;
  std::vector<Vec3f> points, normals;  ///< Every workspace's fine level, in pack order.
  std::vector<std::uint32_t> start;    ///< First merged point of each workspace, plus the end.
  std::unique_ptr<FeatureIndex> index;
};

WholeBuildingRegistration::WholeBuildingRegistration(const Pack& pack,
                                                     const RegistrationOptions& options,
                                                     const PackFile* file)
    : impl_(std::make_unique<Impl>(Impl{pack, file, options, {}, {}, {}, {}})) {
  std::vector<const QuantizedFpfh*> segments;
  for (const PackWorkspace& ws : pack.workspaces) {
    const PackLevel& fine = ws.level(PackLevelId::Fine);
    impl_->start.push_back(std::uint32_t(impl_->points.size()));
    impl_->points.insert(impl_->points.end(), fine.points.begin(), fine.points.end());
    impl_->normals.insert(impl_->normals.end(), fine.normals.begin(), fine.normals.end());
    segments.push_back(&fine.fpfh);
  }
  impl_->start.push_back(std::uint32_t(impl_->points.size()));
  impl_->index = std::make_unique<FeatureIndex>(
      segments, principalAxes(segments, options.featureDimensions), options.featureRerank);
}

WholeBuildingRegistration::~WholeBuildingRegistration() = default;

WholeBuildingRegistration::Result WholeBuildingRegistration::registerScan(
    const PreparedScan& scan) const {
  const Impl& m = *impl_;
  const RegistrationOptions& o = m.options;
  Result out;
  const std::vector<std::uint32_t> sources = correspondenceSources(scan.fine, o);
  std::vector<Correspondence> matches;
  std::vector<FeatureIndex::Hit> hits;
  for (std::uint32_t s : sources) {
    m.index->nearest(&scan.fine.fpfh[std::size_t(s) * kFpfhBins], 1, o.featureSearchEpsilon, hits);
    if (!hits.empty()) matches.push_back({s, m.start[hits.front().segment] + hits.front().index});
  }
  RansacOptions ro;
  ro.iterations = o.fineIterations;
  ro.inlierDistanceM = o.inlierFactor * float(m.pack.parameters.fineM);
  ro.seed = o.seed;
  const RansacResult ransac =
      ransacYaw(scan.fine.points, scan.fine.normals, m.points, m.normals, matches, ro);
  if (ransac.best.inliers == 0) return out;
  const YawPose pose =
      refineYawPose(scan.fine.points, m.points, matches, ransac.best.pose, ro.inlierDistanceM);
  // The room is the one holding most of the inliers.
  std::vector<std::size_t> votes(m.pack.workspaces.size(), 0);
  for (const Correspondence& c : matches) {
    if ((pose.apply(scan.fine.points[c.source]) - m.points[c.target]).norm() > ro.inlierDistanceM)
      continue;
    const auto room = std::upper_bound(m.start.begin(), m.start.end(), c.target) - m.start.begin();
    ++votes[std::size_t(room - 1)];
  }
  out.workspace = int(std::max_element(votes.begin(), votes.end()) - votes.begin());
  // The same multi-scale ICP as Plumb's refinement, on that room's base level.
  const PackLevel& inMemory =
      m.pack.workspaces[std::size_t(out.workspace)].level(PackLevelId::Base);
  PackLevel read;
  if (inMemory.points.empty() && m.file != nullptr)
    read = m.file->readLevel(std::size_t(out.workspace), PackLevelId::Base);
  const PackLevel& base = inMemory.points.empty() ? read : inMemory;
  IcpOptions icp;
  icp.convergence = o.icpConvergence;
  for (float f : o.icpRadiusFactors)
    icp.phases.push_back({f * float(m.pack.parameters.baseM), o.icpIterationsPerPhase});
  const std::vector<Vec3f> source = stridedSubset(scan.base.points, o.polishSourcePoints);
  const Eigen::Matrix4f refined =
      icpPointToPlane(source, base.points, base.normals, pose.matrix(), icp).transform;
  Eigen::Matrix4d toBim = Eigen::Matrix4d::Identity();
  toBim.topRightCorner<3, 1>() = m.pack.origin;
  out.T_bim_from_world = toBim * refined.cast<double>() * scan.scanFromWorld;
  return out;
}

}  // namespace plumb
