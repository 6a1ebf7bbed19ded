#pragma once
// The directions a capture looked in, seen from the headset: azimuth and elevation bins of the
// scan's points around the headset's place. Coverage asks how much of the model the scan shows
// in these directions only. A capture that turned half way, or whose wearer looked down, did not
// look at the rest of the room: not seeing it there says nothing about the pose.

#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

class ViewedDirections {
 public:
  /// `points` and `headset` in the scan frame (Z up). A bin of `binDeg` x `binDeg` (azimuth x
  /// elevation) counts as looked at when at least `minPoints` of `points` fall in it.
  ViewedDirections(const std::vector<Vec3f>& points, const Vec3f& headset, double binDeg = 10.0,
                   int minPoints = 3);

  /// Whether the capture looked along `direction` (scan frame, any length > 0).
  bool contains(const Vec3f& direction) const;
  /// The share of all direction bins (weighted by solid angle) the capture looked at.
  double solidAngleShare() const;

 private:
  int binOf(const Vec3f& direction) const;
  double binRad_;
  int azimuthBins_, elevationBins_;
  std::vector<bool> viewed_;
};

}  // namespace plumb
