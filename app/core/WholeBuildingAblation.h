#pragma once
// The reference method's "whole building as one cloud" ablation (METHOD.md, reference results):
// one RANSAC over every workspace's fine level merged into a single cloud, with the same
// features, iterations and ICP as Plumb's precision stage, instead of the per-room coarse and
// fine stages. It answers with confidence, like the peers.

#include <memory>

#include "headset/registration/Registration.h"

namespace plumb {

class WholeBuildingRegistration {
 public:
  /// Merges the pack's fine levels and indexes their descriptors (not timed: a pack load).
  WholeBuildingRegistration(const Pack& pack, const RegistrationOptions& options,
                            const PackFile* file);
  ~WholeBuildingRegistration();

  struct Result {
    int workspace = -1;  ///< The room holding most of the RANSAC inliers.
    Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  };
  Result registerScan(const PreparedScan& scan) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plumb
