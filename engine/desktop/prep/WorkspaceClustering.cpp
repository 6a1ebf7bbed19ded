#include "desktop/prep/WorkspaceClustering.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <queue>

#include "desktop/prep/Louvain.h"

namespace plumb {
namespace {

constexpr std::size_t kMinTestedToMerge = 12;  ///< Sight lines needed to judge two clusters.
constexpr std::size_t kMinSplitFactor =
    8;  ///< Communities under 8 x minWorkspaceProbes stay whole.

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

/// Greedy merging of the most mutually visible cluster pairs. The sight-line counts between
/// clusters are gathered once and combined as clusters merge.
void mergeVisibleClusters(const VisibilityGraph& graph, double threshold,
                          std::vector<std::uint32_t>& cluster) {
  std::uint32_t labels = 0;
  for (std::uint32_t c : cluster) labels = std::max(labels, c + 1);
  std::vector<std::map<std::uint32_t, PairStats>> between(labels);
  for (const auto& [key, p] : betweenClusters(graph, cluster)) {
    between[key.first][key.second] = p;
    between[key.second][key.first] = p;
  }
  std::vector<std::uint32_t> parent(labels);
  std::iota(parent.begin(), parent.end(), 0u);
  // Candidates by ratio, best first; an entry is stale when its pair's counts changed since.
  struct Candidate {
    double ratio;
    std::uint32_t a, b;
    std::size_t tested;
    bool operator<(const Candidate& o) const {
      return ratio != o.ratio ? ratio < o.ratio : (a != o.a ? a > o.a : b > o.b);
    }
  };
  std::priority_queue<Candidate> queue;
  const auto offer = [&](std::uint32_t a, std::uint32_t b, const PairStats& p) {
    if (p.tested < kMinTestedToMerge) return;
    const double ratio = double(p.visible) / double(p.tested);
    if (ratio >= threshold) queue.push({ratio, std::min(a, b), std::max(a, b), p.tested});
  };
  for (std::uint32_t a = 0; a < labels; ++a)
    for (const auto& [b, p] : between[a])
      if (a < b) offer(a, b, p);
  while (!queue.empty()) {
    const Candidate best = queue.top();
    queue.pop();
    const auto it = between[best.a].find(best.b);
    if (it == between[best.a].end() || it->second.tested != best.tested) continue;  // stale
    const std::uint32_t keep = best.a, gone = best.b;
    parent[gone] = keep;
    for (const auto& [other, p] : between[gone]) {
      between[other].erase(gone);
      if (other == keep) continue;
      PairStats& merged = between[keep][other];
      merged.tested += p.tested;
      merged.visible += p.visible;
      between[other][keep] = merged;
    }
    between[keep].erase(gone);
    between[gone].clear();
    for (const auto& [other, p] : between[keep]) offer(keep, other, p);
  }
  for (std::uint32_t& c : cluster) c = findRoot(parent, c);
}

/// Louvain, then Louvain again inside each community, until communities stop splitting or
/// get small. Modularity cannot resolve communities much smaller than the square root of the
/// graph's edge count (Fortunato and Barthelemy 2007), so one pass on a large floor lumps
/// neighbouring rooms together; re-clustering each community on its own subgraph removes that
/// limit. Pieces of one room that this over-splits are glued back by mergeVisibleClusters.
std::vector<std::uint32_t> recursiveCommunities(std::uint32_t nodeCount,
                                                const std::vector<WeightedEdge>& edges,
                                                double resolution, std::size_t minSplitSize) {
  std::vector<std::uint32_t> cluster = louvainCommunities(nodeCount, edges, resolution);
  std::uint32_t labels = 0;
  for (std::uint32_t c : cluster) labels = std::max(labels, c + 1);
  if (labels <= 1) return cluster;
  std::vector<std::vector<std::uint32_t>> members(labels);
  for (std::uint32_t i = 0; i < nodeCount; ++i) members[cluster[i]].push_back(i);
  std::vector<std::vector<WeightedEdge>> inside(labels);
  std::vector<std::uint32_t> local(nodeCount);
  for (const auto& m : members)
    for (std::uint32_t k = 0; k < m.size(); ++k) local[m[k]] = k;
  for (const WeightedEdge& e : edges) {
    if (cluster[e.a] == cluster[e.b])
      inside[cluster[e.a]].push_back({local[e.a], local[e.b], e.weight});
  }
  std::vector<std::uint32_t> out(nodeCount);
  std::uint32_t next = 0;
  for (std::uint32_t c = 0; c < labels; ++c) {
    const auto& m = members[c];
    if (m.size() < minSplitSize) {
      for (std::uint32_t i : m) out[i] = next;
      ++next;
      continue;
    }
    const std::vector<std::uint32_t> sub =
        recursiveCommunities(std::uint32_t(m.size()), inside[c], resolution, minSplitSize);
    std::uint32_t subLabels = 0;
    for (std::uint32_t k = 0; k < m.size(); ++k) {
      out[m[k]] = next + sub[k];
      subLabels = std::max(subLabels, sub[k] + 1);
    }
    next += subLabels;
  }
  return out;
}

}  // namespace

std::vector<std::int32_t> clusterWorkspaces(std::uint32_t probeCount, const VisibilityGraph& graph,
                                            const PackParameters& parameters) {
  std::vector<WeightedEdge> edges;
  for (const SightLine& s : graph.tested) {
    if (s.visible) edges.push_back({s.a, s.b, 1.0});
  }
  const auto minProbes = std::size_t(std::max(1, parameters.minWorkspaceProbes));
  std::vector<std::uint32_t> cluster = recursiveCommunities(
      probeCount, edges, parameters.clusterResolution, kMinSplitFactor * minProbes);
  mergeVisibleClusters(graph, parameters.mergeVisibility, cluster);

  // Small clusters: join the neighbour seen most, else drop.
  const std::uint32_t labels =
      cluster.empty() ? 0 : *std::max_element(cluster.begin(), cluster.end()) + 1;
  std::vector<std::size_t> sizes(labels, 0);
  for (std::uint32_t c : cluster) ++sizes[c];
  std::vector<std::uint32_t> parent(labels);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<bool> dropped(labels, false);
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
