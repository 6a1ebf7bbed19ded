#pragma once
// A synthetic Long Throw ray table shaped like a real device's (FIELD-FACTS.md): 320 x 288 unit
// rays in the camera frame (+x right, +y down, +z forward), taken at pixel centres, with a focal
// length of about 252 px at the centre and a field of view of about -44..+41 degrees
// horizontally and -44..+32 degrees vertically. The lens is modelled as
// r = f theta (1 - k1 theta^2 - k2 theta^4), an equidistant projection with a roll-off whose two
// terms put the left and top edges at 44 degrees and the right and bottom ones at 41 and 32.

#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

struct LongThrowLens {
  double focalPx = 252.0;
  double k1 = 0.641;  ///< In r = f theta (1 - k1 theta^2 - k2 theta^4).
  double k2 = -0.679;
  double centreXPx = 166.0;  ///< Principal point (pixel units, from the left edge).
  double centreYPx = 166.0;  ///< From the top edge.
};

/// Row-major (rows outer) 320 x 288 unit rays.
std::vector<Vec3f> syntheticLongThrowLut(const LongThrowLens& lens = {});

}  // namespace plumb
