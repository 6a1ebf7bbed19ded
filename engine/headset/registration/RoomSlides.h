#pragma once
// The other places of a long room where the scan may fit as well as where it was found
// (METHOD.md section 5). A standing sweep in a corridor sees a few metres of two walls; the same
// few metres stand tens of metres along it, and RANSAC, which finds the best of its hypotheses,
// may keep only one of them. The leader's pose is moved so that the headset stands at the
// room's probes, with its heading and half a turn from it; the places that explain about as
// much of the scan as the leader does are refined as rivals of the winner (never winners: in a
// building that is one workspace of rooms alike they outscored the truth more often than they
// found it), so that a corridor that looks the same at two places answers `ambiguous`.
// Internal to registration.

#include <vector>

#include "headset/pack/Pack.h"
#include "headset/registration/PoseRefiner.h"
#include "headset/registration/Ransac.h"
#include "headset/registration/RegistrationOptions.h"

namespace plumb {

/// Starts at the other places of `room` (the leader's workspace) whose screen is at least
/// options.slideScreenShare of the leader's, distinct from the leader and from each other, best
/// first, at most options.maxSlides; none in a room shorter than options.slideMinRoomM.
std::vector<YawPose> roomSlides(const ScoredPose& leader, const PackWorkspace& room,
                                const PoseRefiner& refiner, const RegistrationOptions& options);

}  // namespace plumb
