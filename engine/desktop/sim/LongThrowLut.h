#pragma once
// A synthetic Long Throw ray table shaped like a real device's (FIELD-FACTS.md): 320 x 288 unit
// rays in the camera frame (+x right, +y down, +z forward), taken at pixel centres, with a focal
// length of about 252 px at the centre and a field of view of about -44..+41 degrees
// horizontally and -44..+32 degrees vertically. The lens is modelled as r = f theta (1 - k
// theta^2), an equidistant projection with barrel roll-off, which fits those figures.

#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

struct LongThrowLens {
  double focalPx = 252.0;
  double rollOff = 0.24;     ///< k in r = f theta (1 - k theta^2).
  double centreXPx = 166.0;  ///< Principal point (pixel units, from the left edge).
  double centreYPx = 166.0;  ///< From the top edge.
};

/// Row-major (rows outer) 320 x 288 unit rays.
std::vector<Vec3f> syntheticLongThrowLut(const LongThrowLens& lens = {});

}  // namespace plumb
