#pragma once
// The scan as a depth map around the headset: for each direction bin, the range of the nearest
// scan point. Coverage asks of a model surface the scan does not show whether something the
// scan did see stands in front of it along the sight line (a crate, a person, a wall built
// nearer): hidden, it says nothing about the pose, where a surface in plain view that the scan
// does not show counts against it.

#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

class ScanDepthMap {
 public:
  /// `points` and `headset` in the scan frame (Z up). Each point covers the bins its footprint
  /// of `spacingM` (the points' spacing) spans at its range. A surface is hidden when a scan
  /// point lies more than `marginM` nearer along its sight line.
  ScanDepthMap(const std::vector<Vec3f>& points, Vec3f headset, float spacingM, float marginM,
               double binDeg = 1.0);

  /// Whether a scan point stands in front of `point` (scan frame), as above.
  bool hides(const Vec3f& point) const;

 private:
  int elevationBin(double elevation) const;
  int azimuthBin(double azimuth) const;
  Vec3f headset_;
  float marginM_;
  double binRad_;
  int azimuthBins_, elevationBins_;
  std::vector<float> nearest_;  ///< Per bin (elevation outer), metres; +inf where none.
};

}  // namespace plumb
