#pragma once
// Which room of the pack the headset stands in, and its pose (METHOD.md sections 3 to 5):
// edge-aware scan features, a coarse RANSAC stage over every workspace (by default fine
// descriptors of coarse-spaced keypoints, judged at the coarse level), a precision stage on the
// best candidates at the fine level, then multi-scale point-to-plane ICP at the base level.
// The result says `registered` only when the pose fits well and no other room, and no other
// pose in the same room (a symmetry, a featureless corridor), fits nearly as well; otherwise
// `ambiguous` or `failed`, never a confident guess. With a pose prior (a walk's last pose and
// its tracking since) a local search near it replaces the searches (PriorSearch.h).
//
// The stages, each a function with a typed result:
//   prepareSearch -> coarseStage -> precisionStage     (SearchStages.h)
//   -> refineLeaders -> sameRoomAlternatives -> settle (RefinementStages.h)
//   -> decideStatus                                    (Decision.h)

#include <memory>
#include <vector>

#include "headset/common/Progress.h"
#include "headset/pack/Pack.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/Decision.h"
#include "headset/registration/RegistrationFrames.h"
#include "headset/registration/RegistrationOptions.h"
#include "headset/registration/RegistrationResult.h"
#include "headset/registration/ScanPreparation.h"
#include "headset/registration/Twins.h"

namespace plumb {

struct WorkspaceIndex;
class WorkspaceBaseCache;

/// What of a pack registration keeps in memory: the fine and coarse points and the fine
/// descriptors (the coarse ones only for the reference coarse stage); base levels are read on
/// demand and per-point elements are not needed.
PackLoad registrationPackLoad(const RegistrationOptions& options);

/// The model side, built once when a pack is loaded: feature indices and search grids per
/// workspace. The pack (and `file`) must outlive it.
///
/// The coarse and fine levels must be in memory. A workspace's base level may be left out of
/// memory when `file` is given: it is then read from the file when that workspace is refined,
/// which keeps a headset's memory to the features plus a few rooms' dense points.
class RegistrationModel {
 public:
  RegistrationModel(const Pack& pack, const RegistrationOptions& options,
                    const PackFile* file = nullptr);
  ~RegistrationModel();
  const Pack& pack() const { return pack_; }
  double buildSeconds() const { return buildSeconds_; }
  /// The pack's twin rooms (Twins.h), found when the model is built.
  const std::vector<TwinPair>& twins() const { return twins_; }
  double twinSeconds() const { return twinSeconds_; }

  RegistrationResult registerScan(const PreparedScan& scan, const RegistrationOptions& options,
                                  const Progress& progress = {}) const;

 private:
  /// registerScan with options.prior.pose: the local search (PriorSearch.h).
  RegistrationResult registerNearPrior(const PreparedScan& scan, const RegistrationOptions& options,
                                       const Progress& progress) const;

  const Pack& pack_;
  const PackFile* file_;
  std::vector<std::unique_ptr<WorkspaceIndex>> workspaces_;
  std::vector<TwinPair> twins_;
  std::unique_ptr<WorkspaceBaseCache> baseCache_;  ///< Rooms' base levels between registrations.
  double buildSeconds_ = 0, twinSeconds_ = 0;
};

}  // namespace plumb
