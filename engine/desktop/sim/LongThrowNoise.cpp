#include "desktop/sim/LongThrowNoise.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "desktop/prep/SphereDirections.h"
#include "headset/capture/Recording.h"

namespace plumb {
namespace {

constexpr int kW = kLongThrowWidth, kH = kLongThrowHeight;

double gaussianFromBits(std::uint64_t a) {
  // Box-Muller from two independent uniforms.
  const double u1 = std::max(unitFromBits(mixSeed(a)), 1e-12), u2 = unitFromBits(mixSeed(a + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

/// Share of the window's valid neighbours that lie in front of this pixel's surface plane by
/// more than 1 cm, on a surface turned by more than 45 degrees: the pixel sits in a concave
/// corner and light bounces back to it from there.
double concavity(const CleanFrame& f, int x, int y, int window) {
  const std::size_t i = std::size_t(y) * kW + x;
  int near = 0, concave = 0;
  for (int dy = -window; dy <= window; dy += 2) {
    for (int dx = -window; dx <= window; dx += 2) {
      const int nx = x + dx, ny = y + dy;
      if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= kW || ny >= kH) continue;
      const std::size_t j = std::size_t(ny) * kW + nx;
      if (!std::isfinite(f.rangeM[j])) continue;
      ++near;
      if (f.normalCam[i].dot(f.normalCam[j]) < 0.7f &&
          (f.pointCam[j] - f.pointCam[i]).dot(f.normalCam[i]) > 0.01f)
        ++concave;
    }
  }
  return near ? double(concave) / near : 0.0;
}

}  // namespace

std::vector<std::uint16_t> applyLongThrowNoise(const CleanFrame& f, const LongThrowNoise& n,
                                               std::uint64_t seed) {
  std::vector<std::uint16_t> out(std::size_t(kW) * kH, 0);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::size_t i = std::size_t(y) * kW + x;
      double r = f.rangeM[i];
      if (!std::isfinite(r)) continue;
      const std::uint64_t s = mixSeed(seed ^ (std::uint64_t(i) * 0x9E3779B97F4A7C15ull));
      if (unitFromBits(mixSeed(s + 11)) < n.randomInvalidShare) continue;
      if (f.incidenceCos[i] < n.grazingCos) continue;
      const std::int32_t e = f.element[i];
      if (e >= 0 && unitFromBits(mixSeed(std::uint64_t(e) * 7919 + 3)) < n.darkElementShare &&
          unitFromBits(mixSeed(s + 13)) < n.darkInvalidShare)
        continue;
      // Flying pixel: a neighbour across a depth edge pulls the value part-way.
      double edgeRange = r;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= kW || ny >= kH) continue;
        const float rn = f.rangeM[std::size_t(ny) * kW + nx];
        if (std::isfinite(rn) && std::fabs(rn - r) > n.flyingEdgeM &&
            std::fabs(rn - r) > std::fabs(edgeRange - r))
          edgeRange = rn;
      }
      if (edgeRange != r && unitFromBits(mixSeed(s + 17)) < n.flyingShare)
        r += (edgeRange - r) * unitFromBits(mixSeed(s + 19));
      else if (n.multipathBiasM > 0)
        r += n.multipathBiasM * concavity(f, x, y, n.multipathWindowPx);
      const double sigma = (n.sigma0M + n.sigmaPerM2 * r * r) /
                           std::max<double>(f.incidenceCos[i], n.minIncidenceCos);
      r += sigma * gaussianFromBits(s + 23);
      if (r > n.maxRangeM || r <= 0) continue;
      out[i] = std::uint16_t(std::min(65535.0, std::round(r * 1000.0)));
    }
  }
  return out;
}

std::vector<std::uint16_t> activeBrightness(const CleanFrame& f) {
  std::vector<std::uint16_t> out(f.rangeM.size(), 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(f.rangeM[i])) continue;
    const double r = std::max(0.2f, f.rangeM[i]);
    out[i] = std::uint16_t(std::min(65535.0, 4000.0 * f.incidenceCos[i] / (r * r)));
  }
  return out;
}

}  // namespace plumb
