#include "desktop/prep/Louvain.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace plumb {
namespace {

struct Graph {
  std::vector<std::uint32_t> offsets;  ///< CSR
  std::vector<std::uint32_t> targets;
  std::vector<double> weights;
  std::vector<double> selfLoops;
  std::vector<double> degrees;  ///< Weighted degree, self loops counted twice.
  double totalWeight = 0;       ///< Sum of all edge weights (m).

  std::uint32_t size() const { return std::uint32_t(degrees.size()); }
};

Graph buildGraph(std::uint32_t n, const std::vector<WeightedEdge>& edges) {
  Graph g;
  g.offsets.assign(n + 1, 0);
  g.selfLoops.assign(n, 0);
  g.degrees.assign(n, 0);
  for (const WeightedEdge& e : edges) {
    if (e.a == e.b) {
      g.selfLoops[e.a] += e.weight;
      g.degrees[e.a] += 2 * e.weight;
    } else {
      ++g.offsets[e.a + 1];
      ++g.offsets[e.b + 1];
      g.degrees[e.a] += e.weight;
      g.degrees[e.b] += e.weight;
    }
    g.totalWeight += e.weight;
  }
  std::partial_sum(g.offsets.begin(), g.offsets.end(), g.offsets.begin());
  g.targets.resize(g.offsets.back());
  g.weights.resize(g.offsets.back());
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (const WeightedEdge& e : edges) {
    if (e.a == e.b) continue;
    g.targets[fill[e.a]] = e.b;
    g.weights[fill[e.a]++] = e.weight;
    g.targets[fill[e.b]] = e.a;
    g.weights[fill[e.b]++] = e.weight;
  }
  return g;
}

/// One level of local moves; returns true when any node changed community.
bool moveNodes(const Graph& g, double resolution, std::vector<std::uint32_t>& community) {
  const std::uint32_t n = g.size();
  std::vector<double> total(n, 0.0);  // sum of degrees per community
  for (std::uint32_t i = 0; i < n; ++i) total[community[i]] += g.degrees[i];
  const double m2 = 2 * g.totalWeight;
  if (m2 == 0) return false;
  std::vector<double> linkTo(n, 0.0);
  std::vector<std::uint32_t> touched;
  bool changedAny = false;
  for (int pass = 0; pass < 64; ++pass) {
    bool changed = false;
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t own = community[i];
      touched.clear();
      for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
        const std::uint32_t c = community[g.targets[k]];
        if (linkTo[c] == 0) touched.push_back(c);
        linkTo[c] += g.weights[k];
      }
      total[own] -= g.degrees[i];
      std::uint32_t best = own;
      double bestGain = linkTo[own] - resolution * total[own] * g.degrees[i] / m2;
      for (std::uint32_t c : touched) {
        const double gain = linkTo[c] - resolution * total[c] * g.degrees[i] / m2;
        if (gain > bestGain + 1e-12) {
          bestGain = gain;
          best = c;
        }
      }
      total[best] += g.degrees[i];
      community[i] = best;
      if (best != own) changed = true;
      for (std::uint32_t c : touched) linkTo[c] = 0;
      linkTo[own] = 0;
    }
    if (!changed) break;
    changedAny = true;
  }
  return changedAny;
}

std::vector<std::uint32_t> renumber(std::vector<std::uint32_t>& labels) {
  std::unordered_map<std::uint32_t, std::uint32_t> map;
  for (std::uint32_t& l : labels) {
    const auto it = map.emplace(l, std::uint32_t(map.size())).first;
    l = it->second;
  }
  return labels;
}

}  // namespace

std::vector<std::uint32_t> louvainCommunities(std::uint32_t nodeCount,
                                              const std::vector<WeightedEdge>& edges,
                                              double resolution) {
  std::vector<std::uint32_t> membership(nodeCount);
  std::iota(membership.begin(), membership.end(), 0u);
  std::vector<WeightedEdge> levelEdges = edges;
  std::uint32_t levelSize = nodeCount;
  for (int level = 0; level < 32; ++level) {
    const Graph g = buildGraph(levelSize, levelEdges);
    std::vector<std::uint32_t> community(levelSize);
    std::iota(community.begin(), community.end(), 0u);
    if (!moveNodes(g, resolution, community)) break;
    renumber(community);
    std::uint32_t communities = 0;
    for (std::uint32_t c : community) communities = std::max(communities, c + 1);
    for (std::uint32_t& m : membership) m = community[m];
    // Aggregate: one node per community, edge weights summed.
    std::unordered_map<std::uint64_t, double> merged;
    for (const WeightedEdge& e : levelEdges) {
      std::uint32_t a = community[e.a], b = community[e.b];
      if (a > b) std::swap(a, b);
      merged[(std::uint64_t(a) << 32) | b] += e.weight;
    }
    levelEdges.clear();
    for (const auto& [key, w] : merged)
      levelEdges.push_back({std::uint32_t(key >> 32), std::uint32_t(key & 0xFFFFFFFF), w});
    std::sort(levelEdges.begin(), levelEdges.end(),
              [](const WeightedEdge& x, const WeightedEdge& y) {
                return x.a != y.a ? x.a < y.a : x.b < y.b;
              });
    if (communities == levelSize) break;
    levelSize = communities;
  }
  renumber(membership);
  return membership;
}

}  // namespace plumb
