#pragma once
// What a simulated sweep and a simulated walk share: where a person can stand in a workspace,
// one Long Throw depth frame cast into the as-built scene, the world frame a capture starts in,
// and the truth's matrices.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "desktop/raycast/RayScene.h"
#include "desktop/sim/AsBuiltScene.h"
#include "desktop/sim/LongThrowNoise.h"
#include "headset/capture/Recording.h"
#include "headset/pack/Pack.h"

namespace plumb {

/// The first frame's timestamp of a simulated recording (FILETIME, late 2025).
constexpr std::uint64_t kSimulatedFirstTimestamp = 134'100'000'000'000'000ull;

/// The standing points of `workspace` (mesh frame): the floor below each probe with a floor 1 to
/// 2.2 m below it, at least 0.6 m of clearance, and nothing but a floor to stand on (not a table
/// or a bed); or, when no probe has all of these, below any probe over a surface. Throws
/// Error(InvalidArgument) naming the workspace when it has none.
std::vector<Vec3f> standingFloors(const PackWorkspace& workspace, const RayScene& scene);

/// True when the surface at `floor` is one to stand on: no other upward-facing surface lies 0.1
/// to 1.5 m below it. A table, a bed or a sofa stands on a floor that close below; a slab has
/// only its own underside there (and the layers of its build-up within 0.1 m), then the storey
/// below or nothing.
bool floorToStandOn(const RayScene& scene, const Vec3f& floor);

/// One depth frame's rays cast into the as-built scene from `camToScene` (camera -> mesh).
CleanFrame castDepthFrame(const RayScene& scene, const AsBuiltScene& asBuilt,
                          const std::vector<Vec3f>& lut, const Eigen::Matrix4d& camToScene);

/// T_bim_from_world for a world whose origin is the first head position at `eyeBim`, its -Z
/// (the first gaze) along `headingDeg` in BIM (from +X, counter-clockwise).
Eigen::Matrix4d bimFromCaptureStart(double headingDeg, const Vec3d& eyeBim);

/// The 16 entries of `m`, row by row, as truth.json writes its poses.
nlohmann::json matrixRowMajor(const Eigen::Matrix4d& m);

/// What the as-built site changed, as truth.json lists it: clutter, removed and moved elements.
nlohmann::json deviationsJson(const AsBuiltScene::Summary& deviations);

}  // namespace plumb
