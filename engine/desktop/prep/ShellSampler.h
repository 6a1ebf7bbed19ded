#pragma once
// Step 4 of METHOD.md section 1: the inner shell of a workspace. From every probe, `rays`
// directions uniform on the sphere (a Fibonacci lattice under a random rotation per probe);
// only the first hit of each: what a person in the room sees, never a wall cavity or a hidden
// installation behind it. Whichever way the triangle hit is wound: IFC exports wind faces
// inward often enough (duplex's upper party wall faces away from unit B), and the sensor sees a
// surface either way. (Probes inside solids are already refused by the probe field.)

#include <cstdint>
#include <vector>

#include "desktop/raycast/RayScene.h"
#include "headset/pack/Pack.h"

namespace plumb {

struct ShellSamples {
  std::vector<Vec3f> points;
  std::vector<std::uint32_t> triangles;  ///< Triangle hit, per point.
  std::vector<std::uint32_t> probes;     ///< Index into the probes given, per point.
};

/// `probes` in the scene's frame. Deterministic for a given seed at any thread count.
ShellSamples sampleShell(const RayScene& scene, const std::vector<Vec3f>& probes,
                         const std::vector<std::uint64_t>& probeSeeds,
                         const PackParameters& parameters);

}  // namespace plumb
