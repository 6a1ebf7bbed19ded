#pragma once
// Louvain community detection (Blondel et al. 2008) on an undirected weighted graph:
// greedy local moves that raise modularity, then aggregation, repeated until stable.
// Deterministic: nodes are visited in index order.

#include <cstdint>
#include <vector>

namespace plumb {

struct WeightedEdge {
  std::uint32_t a;
  std::uint32_t b;
  double weight;
};

/// Community label (0..k-1, numbered by first appearance) for each of `nodeCount` nodes.
/// `resolution` is the modularity resolution (1 = classic modularity).
std::vector<std::uint32_t> louvainCommunities(std::uint32_t nodeCount,
                                              const std::vector<WeightedEdge>& edges,
                                              double resolution = 1.0);

}  // namespace plumb
