#include "headset/registration/ViewedDirections.h"

#include <algorithm>
#include <cmath>

namespace plumb {

ViewedDirections::ViewedDirections(const std::vector<Vec3f>& points, const Vec3f& headset,
                                   double binDeg, int minPoints)
    : binRad_(std::clamp(binDeg, 1.0, 90.0) * M_PI / 180.0),
      azimuthBins_(int(std::ceil(2 * M_PI / binRad_))),
      elevationBins_(int(std::ceil(M_PI / binRad_))),
      viewed_(std::size_t(azimuthBins_ * elevationBins_), false) {
  std::vector<int> counts(viewed_.size(), 0);
  for (const Vec3f& p : points) {
    const int bin = binOf(p - headset);
    if (bin >= 0) ++counts[std::size_t(bin)];
  }
  for (std::size_t b = 0; b < counts.size(); ++b) viewed_[b] = counts[b] >= minPoints;
}

int ViewedDirections::binOf(const Vec3f& d) const {
  const double horizontal = std::hypot(double(d.x()), double(d.y()));
  if (horizontal == 0 && d.z() == 0) return -1;
  const double azimuth = std::atan2(double(d.y()), double(d.x())) + M_PI;     // 0 .. 2 pi
  const double elevation = std::atan2(double(d.z()), horizontal) + M_PI / 2;  // 0 .. pi
  const int a = std::min(azimuthBins_ - 1, int(azimuth / binRad_));
  const int e = std::min(elevationBins_ - 1, int(elevation / binRad_));
  return e * azimuthBins_ + a;
}

bool ViewedDirections::contains(const Vec3f& direction) const {
  const int bin = binOf(direction);
  return bin >= 0 && viewed_[std::size_t(bin)];
}

double ViewedDirections::solidAngleShare() const {
  double seen = 0, all = 0;
  for (int e = 0; e < elevationBins_; ++e) {
    const double lo = -M_PI / 2 + e * binRad_, hi = std::min(M_PI / 2, lo + binRad_);
    const double band = std::sin(hi) - std::sin(lo);  // solid angle of one bin / azimuth width
    for (int a = 0; a < azimuthBins_; ++a) {
      all += band;
      seen += viewed_[std::size_t(e * azimuthBins_ + a)] ? band : 0.0;
    }
  }
  return all > 0 ? seen / all : 0.0;
}

}  // namespace plumb
