#include "desktop/prep/SphereDirections.h"

#include <Eigen/Geometry>
#include <cmath>

namespace plumb {

std::vector<Vec3f> fibonacciSphere(int count) {
  std::vector<Vec3f> dirs;
  dirs.reserve(std::size_t(std::max(count, 0)));
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i;
    dirs.emplace_back(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
  }
  return dirs;
}

Eigen::Matrix3f randomRotation(std::uint64_t seed) {
  const double u1 = unitFromBits(mixSeed(seed));
  const double u2 = unitFromBits(mixSeed(seed + 1));
  const double u3 = unitFromBits(mixSeed(seed + 2));
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2),
                             b * std::sin(2 * M_PI * u3), b * std::cos(2 * M_PI * u3));
  return q.normalized().toRotationMatrix().cast<float>();
}

}  // namespace plumb
