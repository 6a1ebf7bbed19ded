#pragma once
// What a capture still misses, told in the wearer's terms: which way to turn from where the
// headset looks now, and how far. The headset shows it while the user sweeps (live guidance)
// and with a refusal, so that the user knows what to do next.

#include <optional>
#include <string>

#include "headset/capture/ScanFusion.h"

namespace plumb {

/// The widest run of neighbouring heading sectors with too few points.
struct MissingView {
  double centreDeg = 0;  ///< Its centre, about world +Y from -Z (as ScanFusion measures).
  double widthDeg = 0;   ///< How wide it is.
  /// The turn from the last gaze to its centre: positive to the left, within (-180, 180].
  double turnDeg = 0;
};

/// The widest missing view of `fused` (sectors with fewer than `minPoints`), none when every
/// sector has enough points or none has any.
std::optional<MissingView> widestMissingView(const FusedScan& fused, std::size_t minPoints);

/// "turn left about 120 degrees and look at the walls there (90 degrees of the room are not
/// scanned yet)", rounded to 10 degrees; "look at the walls behind you" for a turn of over 170.
std::string guidanceText(const MissingView& view);

/// The guidance for `fused` with the default sector minimum, empty when nothing is missing.
std::string captureGuidance(const FusedScan& fused);

/// The guidance while sweeping, from what `fusion` has fused so far (live capture guidance):
/// the same words the refusal would carry if the capture stopped now.
std::string liveGuidance(const ScanFusion& fusion);

}  // namespace plumb
