#include "desktop/sim/CaptureVariety.h"

#include <array>
#include <random>

namespace plumb {
namespace {

constexpr std::array<std::pair<CaptureKind, const char*>, 4> kNames{{
    {CaptureKind::Standard, "standard"},
    {CaptureKind::Sweep, "sweep"},
    {CaptureKind::Partial, "partial"},
    {CaptureKind::Roam, "roam"},
}};

/// The user's own way of capturing: eye height, frame rate, pace and gaze.
void drawUser(std::mt19937_64& rng, double turnDeg, SimulationOptions& o) {
  std::uniform_real_distribution<double> unit(0, 1);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  constexpr std::array<double, 4> kRatesHz{1, 2, 3, 5};
  o.eyeHeightM = between(1.2, 1.9);
  o.sweep.frameRateHz = kRatesHz[std::uniform_int_distribution<std::size_t>(0, 3)(rng)];
  // 10 to 20 s for a whole turn; at 1 fps a little slower, so that each view has a frame.
  const double secondsPerTurn = between(10, 20) * (o.sweep.frameRateHz < 2 ? 1.5 : 1.0);
  o.sweep.turnDeg = turnDeg;
  o.sweep.durationS = secondsPerTurn * turnDeg / 360.0;
  o.sweep.pitchDownDeg = between(25, 55);
  o.sweep.pitchUpDeg = between(-10, 5);
  o.sweep.nodsPerTurn = between(1.5, 4) * turnDeg / 360.0;
}

}  // namespace

const char* captureKindName(CaptureKind kind) {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "standard";
}

std::optional<CaptureKind> captureKindFromName(const std::string& name) {
  for (const auto& [k, n] : kNames)
    if (name == n) return k;
  return std::nullopt;
}

void drawCapture(CaptureKind kind, std::uint64_t seed, SimulationOptions& o) {
  std::mt19937_64 rng(seed);
  o.worldFromCaptureStart = randomAppStart(kAppStartMaxDistanceM, rng());
  std::uniform_real_distribution<double> unit(0, 1);
  switch (kind) {
    case CaptureKind::Standard:
      break;
    case CaptureKind::Sweep:
      drawUser(rng, 360.0, o);
      break;
    case CaptureKind::Partial:
      drawUser(rng, unit(rng) < 0.5 ? 180.0 : 270.0, o);
      break;
    case CaptureKind::Roam:
      drawUser(rng, 180.0 + 180.0 * unit(rng), o);
      o.roamM = 1.5 + 1.5 * unit(rng);
      break;
  }
}

}  // namespace plumb
