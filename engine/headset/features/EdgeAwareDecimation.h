#pragma once
// Edge-aware decimation (METHOD.md section 3): keep only the points whose neighbourhood is not
// flat, i.e. whose surface variation c = l0 / (l0 + l1 + l2) exceeds `tau`. Wall junctions,
// corners and door frames stay; flat walls and floors, which let RANSAC and ICP slide, go.

#include <cstdint>
#include <vector>

namespace plumb {

constexpr float kDefaultEdgeTau = 0.075f;

/// Indices (ascending) of the points with surfaceVariation > tau.
std::vector<std::uint32_t> selectEdgePoints(const std::vector<float>& surfaceVariation,
                                            float tau = kDefaultEdgeTau);

}  // namespace plumb
