#include "headset/registration/ScanDepthMap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace plumb {
namespace {

/// Bins a point's footprint spans at most on either side: near points are not smeared over
/// the whole view.
constexpr int kMaxSpread = 6;

}  // namespace

ScanDepthMap::ScanDepthMap(const std::vector<Vec3f>& points, Vec3f headset, float spacingM,
                           float marginM, double binDeg)
    : headset_(std::move(headset)),
      marginM_(marginM),
      binRad_(std::clamp(binDeg, 0.25, 10.0) * M_PI / 180.0),
      azimuthBins_(int(std::ceil(2 * M_PI / binRad_))),
      elevationBins_(int(std::ceil(M_PI / binRad_))),
      nearest_(std::size_t(azimuthBins_) * std::size_t(elevationBins_),
               std::numeric_limits<float>::infinity()) {
  for (const Vec3f& p : points) {
    const Vec3f d = p - headset_;
    const auto range = d.norm();
    if (range <= 0) continue;
    const double azimuth = std::atan2(double(d.y()), double(d.x()));
    const double elevation = std::asin(std::clamp(double(d.z() / range), -1.0, 1.0));
    const double half = std::atan2(0.5 * double(spacingM), double(range));
    const int spreadE = std::min(kMaxSpread, int(half / binRad_));
    const double across = std::max(std::cos(elevation), 0.1);  // azimuth bins narrow at the poles
    const int spreadA = std::min(kMaxSpread, int(half / across / binRad_));
    const int e0 = elevationBin(elevation), a0 = azimuthBin(azimuth);
    for (int de = -spreadE; de <= spreadE; ++de) {
      const int e = e0 + de;
      if (e < 0 || e >= elevationBins_) continue;
      for (int da = -spreadA; da <= spreadA; ++da) {
        const int a = (a0 + da + azimuthBins_) % azimuthBins_;
        float& slot = nearest_[std::size_t(e) * std::size_t(azimuthBins_) + std::size_t(a)];
        slot = std::min(slot, range);
      }
    }
  }
}

int ScanDepthMap::elevationBin(double elevation) const {
  return std::clamp(int((elevation + M_PI / 2) / binRad_), 0, elevationBins_ - 1);
}

int ScanDepthMap::azimuthBin(double azimuth) const {
  return std::clamp(int((azimuth + M_PI) / binRad_), 0, azimuthBins_ - 1);
}

bool ScanDepthMap::hides(const Vec3f& point) const {
  const Vec3f d = point - headset_;
  const auto range = d.norm();
  if (range <= 0) return false;
  const double azimuth = std::atan2(double(d.y()), double(d.x()));
  const double elevation = std::asin(std::clamp(double(d.z() / range), -1.0, 1.0));
  const std::size_t bin = std::size_t(elevationBin(elevation)) * std::size_t(azimuthBins_) +
                          std::size_t(azimuthBin(azimuth));
  return nearest_[bin] < range - marginM_;
}

}  // namespace plumb
