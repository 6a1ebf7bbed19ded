#pragma once
// Registration's two RANSAC stages (METHOD.md section 4): the coarse stage over every
// workspace, a structural filter, and the precision stage on its shortlist, ranked two-sided
// (the scan explains the room near the headset, and the room explains the scan). Internal to
// registration; RegistrationModel::registerScan runs them in order.

#include <cstdint>
#include <memory>
#include <vector>

#include "headset/registration/FeatureIndex.h"
#include "headset/registration/Ransac.h"
#include "headset/registration/RegistrationOptions.h"
#include "headset/registration/RegistrationResult.h"
#include "headset/registration/ScanPreparation.h"
#include "headset/registration/WorkspaceIndex.h"

namespace plumb {

/// Scan descriptors ready to search every workspace's index of one level (they share one
/// projection): the rows `sources` of a scan cloud.
struct ScanQueries {
  std::vector<std::uint32_t> sources;
  std::vector<FeatureIndex::Query> queries;
};

/// What both stages search with, taken once from the scan: its correspondence sources and
/// their projected descriptors, the points that judge the hypotheses, and the sensor's place.
struct SearchInput {
  ScanQueries fine;       ///< The fine level's correspondence sources (precision stage).
  ScanQueries keypoints;  ///< Fine descriptors of coarse-spaced keypoints (coarse stage).
  ScanQueries coarse;     ///< The coarse level's own descriptors (reference coarse stage).
  std::vector<Vec3f> coarseVerify, fineVerify;  ///< Points that judge RANSAC's hypotheses.
  Vec3f sensor = Vec3f::Zero();                 ///< The headset's place in the scan frame.
};
SearchInput prepareSearch(const PreparedScan& scan,
                          const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                          const RegistrationOptions& options);

/// A stage's verified poses in one workspace and the fitness of the best.
struct StagePose : VerifiedPoses {
  double fitness = 0;
};

struct CoarseStageResult {
  std::vector<double> fitness;         ///< Per workspace (0 when not searched).
  std::vector<std::size_t> shortlist;  ///< Workspaces for the precision stage, best first.
};
/// With options.coarseStage, RANSAC in every workspace at the coarse level and the
/// options.fineCandidates best by fitness; otherwise every workspace goes on.
CoarseStageResult coarseStage(const PreparedScan& scan, const SearchInput& input,
                              const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                              const RegistrationOptions& options);

struct PrecisionStageResult {
  std::vector<StagePose> poses;                   ///< Per workspace (empty when not searched).
  std::vector<RegistrationCandidate> candidates;  ///< Every workspace, best first.
};
/// RANSAC at the fine level in each shortlisted workspace; candidates ranked by fine score,
/// then fine fitness, then coarse fitness.
PrecisionStageResult precisionStage(const PreparedScan& scan, const SearchInput& input,
                                    const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                                    const CoarseStageResult& coarse, float fineVoxelM,
                                    const RegistrationOptions& options);

}  // namespace plumb
