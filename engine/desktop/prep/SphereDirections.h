#pragma once
// Unit directions spread uniformly over the sphere (Fibonacci lattice), optionally rotated.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "headset/geometry/PointCloud.h"

namespace plumb {

/// `count` directions of the spherical Fibonacci lattice (equal-area, near-uniform).
std::vector<Vec3f> fibonacciSphere(int count);

/// A uniformly random rotation drawn from `seed` (Shoemake's quaternion method).
Eigen::Matrix3f randomRotation(std::uint64_t seed);

/// SplitMix64: a small, well-mixed hash for per-item seeds.
inline std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Uniform double in [0, 1) from a 64-bit value.
inline double unitFromBits(std::uint64_t x) {
  return double(x >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace plumb
