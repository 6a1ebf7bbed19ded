#pragma once
// The error model of the simulated Long Throw sensor. Every term is a parameter; the defaults
// follow what is reported for HoloLens 2 (FIELD-FACTS.md) and for phase-based time-of-flight
// sensors in general.

#include <cstdint>
#include <vector>

#include "headset/geometry/PointCloud.h"

namespace plumb {

struct LongThrowNoise {
  // Range noise (Gaussian, along the ray): sigma = sigma0 + sigmaPerM2 * range^2, divided by
  // max(cos incidence, minIncidenceCos).
  double sigma0M = 0.0015;
  double sigmaPerM2 = 0.0006;
  double minIncidenceCos = 0.25;
  // Multipath: surfaces in concave corners come out behind the real surface, by up to this much
  // where the neighbourhood (within multipathWindowPx) is most concave.
  double multipathBiasM = 0.02;
  int multipathWindowPx = 4;
  // Flying pixels: at a depth edge (neighbour range jump above flyingEdgeM) a pixel takes a
  // blend of the two ranges with this probability.
  double flyingEdgeM = 0.10;
  double flyingShare = 0.5;
  // Invalid pixels (written as 0): beyond maxRangeM, at grazing incidence (cos below
  // grazingCos), on dark surfaces (darkElementShare of the elements, each pixel lost with
  // probability darkInvalidShare) and at random (randomInvalidShare).
  double maxRangeM = 4.0;
  double grazingCos = 0.14;  ///< About 82 degrees.
  double darkElementShare = 0.05;
  double darkInvalidShare = 0.7;
  double randomInvalidShare = 0.01;
};

/// One frame's noise-free render: per pixel (row-major 320 x 288) the range along the ray
/// (infinity for no hit), the cosine of the incidence angle, the camera-frame point and normal,
/// and the element hit (-1 for clutter or nothing).
struct CleanFrame {
  std::vector<float> rangeM;
  std::vector<float> incidenceCos;
  std::vector<Vec3f> pointCam;
  std::vector<Vec3f> normalCam;
  std::vector<std::int32_t> element;
};

/// Applies the model; returns uint16 millimetres (0 = invalid). Deterministic in `seed`.
std::vector<std::uint16_t> applyLongThrowNoise(const CleanFrame& frame, const LongThrowNoise& noise,
                                               std::uint64_t seed);

/// Active brightness: a Lambertian return falling with the square of the range.
std::vector<std::uint16_t> activeBrightness(const CleanFrame& frame);

}  // namespace plumb
