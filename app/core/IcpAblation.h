#pragma once
// The ICP radius ablation of `plumb bench registration --icp-ablation`: from the true pose of
// simulated sweeps, perturbed by low, medium and high initial errors, each radius schedule
// (multi-scale 3.0/3.0/1.2/0.5 x base, and coarse, medium or fine alone) refines the base scan
// against the true room; the table gives the final error and inlier RMSE.

#include <QJsonObject>
#include <QString>

#include "headset/common/Progress.h"

namespace plumb {

struct IcpAblationRequest {
  QString packPath;
  QString modelPath;
  int trials = 10;
  std::uint64_t seed = 1;
};

/// {"low": {"multi-scale": {...}, "coarse": {...}, ...}, "medium": ..., "high": ...}, each with
/// median_t_err_m, median_r_err_deg, median_rmse_m and converged_rate (< 2 cm and 0.5 degree).
QJsonObject runIcpAblation(const IcpAblationRequest& request, const Progress& progress);

}  // namespace plumb
