#pragma once
// The captures users make, drawn at random for the registration benchmark: how they stand,
// turn, walk and look, and where the app started. Every kind starts the app somewhere else, as
// a HoloLens does: its world origin is where the app started, up to 30 m away and turned.

#include <cstdint>
#include <optional>
#include <string>

#include "desktop/sim/SensorSimulator.h"

namespace plumb {

enum class CaptureKind {
  Standard,  ///< The reference sweep: a whole turn standing, eye 1.65 m, 5 fps, 12 s.
  Sweep,     ///< A whole turn standing, with the variety below.
  Partial,   ///< Half or three quarters of a turn standing.
  Roam,      ///< A short walk (1.5-3 m) in the room, turning half to a whole turn.
};

/// "standard", "sweep", "partial", "roam".
const char* captureKindName(CaptureKind kind);
/// The kind named `name`, or none.
std::optional<CaptureKind> captureKindFromName(const std::string& name);

/// How far from the capture the app may have started.
constexpr double kAppStartMaxDistanceM = 30.0;

/// Sets the capture of `options` to one of `kind` drawn with `seed`. Every kind but Standard
/// draws the eye height (1.2-1.9 m), the frame rate (1-5 fps), the capture's length and how far
/// down the user looks (the lowest gaze 25-55 degrees below the horizon, the highest 10 below
/// to 5 above); every kind draws where the app started (randomAppStart).
void drawCapture(CaptureKind kind, std::uint64_t seed, SimulationOptions& options);

}  // namespace plumb
