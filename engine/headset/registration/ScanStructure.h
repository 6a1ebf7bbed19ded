#pragma once
// How well the surfaces a scan shows can fix a pose in plan. Walls in two directions fix both
// horizontal axes; one wall, or a corridor's two parallel walls, leave the scan free to slide
// along them, and no decision rule can tell where it belongs. Registration says so, in the
// wearer's terms, when it refuses such a scan.

#include <string>
#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

struct PlanStructure {
  /// The smaller eigenvalue of the mean of (nx, ny)(nx, ny)^T over the normals (Z up): 0 when
  /// every surface faces one way in plan (or is level), 0.5 for walls all round.
  double weakestShare = 0;
  /// The horizontal direction the surfaces fix least (degrees from +X, counter-clockwise,
  /// within [0, 180)): the one along which the scan could slide.
  double slideHeadingDeg = 0;
};

/// The plan structure of `normals` (unit, in a frame with Z up).
PlanStructure planStructure(const std::vector<Vec3f>& normals);

/// "too little structure: scan the corners, where two walls meet" when `structure` is weaker
/// than `minShare`; empty otherwise.
std::string structureGuidance(const PlanStructure& structure, double minShare);

}  // namespace plumb
