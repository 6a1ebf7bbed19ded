#include "desktop/prep/WorkspaceClustering.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "desktop/prep/Louvain.h"

namespace plumb {
namespace {

constexpr std::size_t kMinTestedToMerge = 12;  ///< Sight lines needed to judge two clusters.

struct PairStats {
  std::size_t tested = 0;
  std::size_t visible = 0;
};

using PairKey = std::pair<std::uint32_t, std::uint32_t>;

std::map<PairKey, PairStats> betweenClusters(const VisibilityGraph& graph,
                                             const std::vector<std::uint32_t>& cluster) {
  std::map<PairKey, PairStats> stats;
  for (const SightLine& s : graph.tested) {
    std::uint32_t a = cluster[s.a], b = cluster[s.b];
    if (a == b) continue;
    if (a > b) std::swap(a, b);
    PairStats& p = stats[{a, b}];
    ++p.tested;
    p.visible += s.visible ? 1 : 0;
  }
  return stats;
}

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

/// Greedy merging of the most mutually visible cluster pairs.
void mergeVisibleClusters(const VisibilityGraph& graph, double threshold,
                          std::vector<std::uint32_t>& cluster) {
  for (;;) {
    const std::map<PairKey, PairStats> stats = betweenClusters(graph, cluster);
    double bestRatio = threshold;
    PairKey best{0, 0};
    bool found = false;
    for (const auto& [key, p] : stats) {
      if (p.tested < kMinTestedToMerge) continue;
      const double ratio = double(p.visible) / double(p.tested);
      if (ratio >= bestRatio && (!found || ratio > bestRatio)) {
        bestRatio = ratio;
        best = key;
        found = true;
      }
    }
    if (!found) return;
    for (std::uint32_t& c : cluster) {
      if (c == best.second) c = best.first;
    }
  }
}

}  // namespace

std::vector<std::int32_t> clusterWorkspaces(std::uint32_t probeCount, const VisibilityGraph& graph,
                                            const PackParameters& parameters) {
  std::vector<WeightedEdge> edges;
  for (const SightLine& s : graph.tested) {
    if (s.visible) edges.push_back({s.a, s.b, 1.0});
  }
  std::vector<std::uint32_t> cluster = louvainCommunities(probeCount, edges, parameters.clusterResolution);
  mergeVisibleClusters(graph, parameters.mergeVisibility, cluster);

  // Small clusters: join the neighbour seen most, else drop.
  const std::uint32_t labels =
      cluster.empty() ? 0 : *std::max_element(cluster.begin(), cluster.end()) + 1;
  std::vector<std::size_t> sizes(labels, 0);
  for (std::uint32_t c : cluster) ++sizes[c];
  std::vector<std::uint32_t> parent(labels);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<bool> dropped(labels, false);
  const auto minProbes = std::size_t(std::max(1, parameters.minWorkspaceProbes));
  std::map<PairKey, PairStats> stats = betweenClusters(graph, cluster);
  for (std::uint32_t c = 0; c < labels; ++c) {
    if (sizes[c] == 0 || sizes[c] >= minProbes) continue;
    std::uint32_t bestNeighbour = c;
    std::size_t bestVisible = 0;
    for (const auto& [key, p] : stats) {
      if (key.first != c && key.second != c) continue;
      const std::uint32_t other = key.first == c ? key.second : key.first;
      if (sizes[other] >= minProbes && p.visible > bestVisible) {
        bestVisible = p.visible;
        bestNeighbour = other;
      }
    }
    if (bestNeighbour == c) {
      dropped[c] = true;
    } else {
      parent[c] = bestNeighbour;
    }
  }
  std::vector<std::int32_t> workspace(probeCount, -1);
  std::map<std::uint32_t, std::int32_t> numbering;
  for (std::uint32_t i = 0; i < probeCount; ++i) {
    const std::uint32_t root = findRoot(parent, cluster[i]);
    if (dropped[root]) continue;
    const auto it = numbering.emplace(root, std::int32_t(numbering.size())).first;
    workspace[i] = it->second;
  }
  return workspace;
}

}  // namespace plumb
