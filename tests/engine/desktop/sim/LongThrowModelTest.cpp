// The simulated Long Throw sensor: the synthetic ray table has the device's shape, and each
// term of the noise model does what its parameter says.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "desktop/sim/LongThrowLut.h"
#include "desktop/sim/LongThrowNoise.h"
#include "headset/capture/Recording.h"

namespace plumb {
namespace {

constexpr int kW = kLongThrowWidth, kH = kLongThrowHeight;

double degrees(double radians) {
  return radians * 180.0 / M_PI;
}

TEST(LongThrowLut, UnitRaysWithTheDevicesFieldOfViewAndFocalLength) {
  const std::vector<Vec3f> lut = syntheticLongThrowLut();
  ASSERT_EQ(lut.size(), std::size_t(kW) * kH);
  for (const Vec3f& r : lut) EXPECT_NEAR(r.norm(), 1.0f, 1e-5f);
  const auto at = [&](int x, int y) { return lut[std::size_t(y) * kW + std::size_t(x)]; };
  const int cy = 166, cx = 166;
  const double left = degrees(std::atan2(at(0, cy).x(), at(0, cy).z()));
  const double right = degrees(std::atan2(at(kW - 1, cy).x(), at(kW - 1, cy).z()));
  const double top = degrees(std::atan2(at(cx, 0).y(), at(cx, 0).z()));
  const double bottom = degrees(std::atan2(at(cx, kH - 1).y(), at(cx, kH - 1).z()));
  EXPECT_NEAR(left, -44, 1.5);
  EXPECT_NEAR(right, 41, 1.5);
  EXPECT_NEAR(top, -44, 1.5);
  EXPECT_NEAR(bottom, 32, 2.0);
  // Focal length at the centre: one pixel step turns the ray by 1/252 rad.
  const double step = std::acos(double(at(cx, cy).dot(at(cx + 1, cy))));
  EXPECT_NEAR(1.0 / step, 252.0, 3.0);
}

CleanFrame wall(float rangeM, float incidenceCos) {
  CleanFrame f;
  const std::size_t n = std::size_t(kW) * kH;
  f.rangeM.assign(n, rangeM);
  f.incidenceCos.assign(n, incidenceCos);
  f.pointCam.assign(n, Vec3f(0, 0, rangeM));
  f.normalCam.assign(n, Vec3f(0, 0, -1));
  f.element.assign(n, 0);
  return f;
}

LongThrowNoise noiseless() {
  LongThrowNoise n;
  n.sigma0M = n.sigmaPerM2 = 0;
  n.multipathBiasM = 0;
  n.flyingShare = 0;
  n.darkElementShare = 0;
  n.randomInvalidShare = 0;
  return n;
}

TEST(LongThrowNoise, EachTermDoesWhatItsParameterSays) {
  // Without noise terms the range comes back in millimetres.
  const std::vector<std::uint16_t> exact = applyLongThrowNoise(wall(2.3456f, 1), noiseless(), 1);
  EXPECT_EQ(exact[1000], 2346);
  // Beyond the maximum range, and at grazing incidence, pixels are invalid.
  EXPECT_EQ(applyLongThrowNoise(wall(4.2f, 1), noiseless(), 1)[1000], 0);
  EXPECT_EQ(applyLongThrowNoise(wall(2.0f, 0.05f), noiseless(), 1)[1000], 0);
  // Random invalid pixels come at their share.
  LongThrowNoise dropping = noiseless();
  dropping.randomInvalidShare = 0.2;
  std::size_t zeros = 0;
  for (std::uint16_t v : applyLongThrowNoise(wall(2.0f, 1), dropping, 3)) zeros += v == 0 ? 1 : 0;
  EXPECT_NEAR(double(zeros) / (kW * kH), 0.2, 0.01);
  // Range noise grows with distance: the spread at 3.5 m exceeds the spread at 1 m.
  const auto spread = [](const std::vector<std::uint16_t>& v) {
    double sum = 0, sum2 = 0;
    for (std::uint16_t x : v) {
      sum += x;
      sum2 += double(x) * x;
    }
    const double mean = sum / double(v.size());
    return std::sqrt(sum2 / double(v.size()) - mean * mean);
  };
  LongThrowNoise ranged = noiseless();
  ranged.sigma0M = 0.0015;
  ranged.sigmaPerM2 = 0.0006;
  const double nearSigma = spread(applyLongThrowNoise(wall(1.0f, 1), ranged, 5));
  const double farSigma = spread(applyLongThrowNoise(wall(3.5f, 1), ranged, 5));
  EXPECT_NEAR(nearSigma, 2.1, 0.4);  // mm: 1.5 + 0.6
  EXPECT_NEAR(farSigma, 8.85, 0.8);  // mm: 1.5 + 0.6 x 12.25
}

TEST(LongThrowNoise, FlyingPixelsAtDepthEdges) {
  CleanFrame f = wall(1.0f, 1);
  for (int y = 0; y < kH; ++y)
    for (int x = kW / 2; x < kW; ++x) {
      const std::size_t i = std::size_t(y) * kW + std::size_t(x);
      f.rangeM[i] = 3.0f;
      f.pointCam[i] = Vec3f(0, 0, 3.0f);
    }
  LongThrowNoise flying = noiseless();
  flying.flyingShare = 1.0;
  const std::vector<std::uint16_t> d = applyLongThrowNoise(f, flying, 2);
  std::size_t between = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x : {kW / 2 - 1, kW / 2}) {
      const std::uint16_t v = d[std::size_t(y) * kW + std::size_t(x)];
      between += v > 1005 && v < 2995 ? 1 : 0;
    }
  }
  EXPECT_GT(between, std::size_t(kH));            // most edge pixels blend the two ranges
  EXPECT_EQ(d[std::size_t(10) * kW + 10], 1000);  // away from the edge nothing changes
}

}  // namespace
}  // namespace plumb
