#include "headset/capture/CaptureGuidance.h"

#include <cmath>

namespace plumb {
namespace {

/// `deg` within (-180, 180].
double wrapped(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d <= -180) d += 360;
  if (d > 180) d -= 360;
  return d;
}

long roundedToTen(double deg) {
  return 10 * std::lround(deg / 10.0);
}

}  // namespace

std::optional<MissingView> widestMissingView(const FusedScan& fused, std::size_t minPoints) {
  const std::vector<std::size_t>& sectors = fused.pointsPerSector;
  const std::size_t n = sectors.size();
  std::size_t missing = 0;
  for (std::size_t s : sectors) missing += s < minPoints ? 1 : 0;
  if (n == 0 || missing == 0 || missing == n) return std::nullopt;
  // Runs of missing sectors around the circle, started just after a covered sector.
  std::size_t start = 0;
  while (sectors[start] < minPoints) ++start;
  std::size_t bestFirst = 0, bestLength = 0, runFirst = 0, runLength = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    const std::size_t s = (start + k) % n;
    if (sectors[s] < minPoints) {
      if (runLength == 0) runFirst = s;
      ++runLength;
      if (runLength > bestLength) {
        bestLength = runLength;
        bestFirst = runFirst;
      }
    } else {
      runLength = 0;
    }
  }
  const double step = 360.0 / double(n);
  MissingView view;
  view.widthDeg = step * double(bestLength);
  // Sector s is centred on s * step.
  view.centreDeg = std::fmod(step * (double(bestFirst) + 0.5 * double(bestLength - 1)), 360.0);
  view.turnDeg = wrapped(view.centreDeg - fused.lastGazeHeadingDeg);
  return view;
}

std::string guidanceText(const MissingView& view) {
  const std::string notScanned = " (" + std::to_string(roundedToTen(view.widthDeg)) +
                                 " degrees of the room are not scanned yet)";
  if (std::fabs(view.turnDeg) > 170)
    return "turn around and look at the walls behind you" + notScanned;
  if (std::fabs(view.turnDeg) < 20) return "look at the walls in front of you" + notScanned;
  return std::string("turn ") + (view.turnDeg > 0 ? "left" : "right") + " about " +
         std::to_string(roundedToTen(std::fabs(view.turnDeg))) +
         " degrees and look at the walls there" + notScanned;
}

std::string liveGuidance(const ScanFusion& fusion) {
  return captureGuidance(fusion.coverage());
}

std::string captureGuidance(const FusedScan& fused) {
  const std::optional<MissingView> view = widestMissingView(fused, FusionOptions{}.sectorMinPoints);
  return view ? guidanceText(*view) : std::string();
}

}  // namespace plumb
