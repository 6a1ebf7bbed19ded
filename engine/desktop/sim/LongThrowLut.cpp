#include "desktop/sim/LongThrowLut.h"

#include <cmath>

#include "headset/capture/Recording.h"

namespace plumb {

std::vector<Vec3f> syntheticLongThrowLut(const LongThrowLens& lens) {
  std::vector<Vec3f> lut;
  lut.reserve(std::size_t(kLongThrowWidth) * kLongThrowHeight);
  for (int y = 0; y < kLongThrowHeight; ++y) {
    for (int x = 0; x < kLongThrowWidth; ++x) {
      const double dx = x + 0.5 - lens.centreXPx, dy = y + 0.5 - lens.centreYPx;
      const double r = std::hypot(dx, dy);
      // Invert r = f theta (1 - k1 theta^2 - k2 theta^4) by Newton's method (the polynomial is
      // increasing over the sensor, so this converges from the equidistant guess).
      double theta = r / lens.focalPx;
      for (int it = 0; it < 30; ++it) {
        const double t2 = theta * theta;
        const double g = lens.focalPx * theta * (1 - lens.k1 * t2 - lens.k2 * t2 * t2) - r;
        const double dg = lens.focalPx * (1 - 3 * lens.k1 * t2 - 5 * lens.k2 * t2 * t2);
        theta -= g / dg;
      }
      const double s = r > 0 ? std::sin(theta) / r : 0.0;
      lut.emplace_back(float(dx * s), float(dy * s), float(std::cos(theta)));
    }
  }
  return lut;
}

}  // namespace plumb
