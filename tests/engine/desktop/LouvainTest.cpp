#include <gtest/gtest.h>

#include "desktop/eval/AdjustedRandIndex.h"
#include "desktop/prep/Louvain.h"

namespace plumb {
namespace {

TEST(Louvain, SeparatesCliquesJoinedByFewEdges) {
  // Four cliques of 12 nodes in a ring, each joined to the next by two edges.
  std::vector<WeightedEdge> edges;
  const int groups = 4, size = 12;
  for (int g = 0; g < groups; ++g) {
    for (int i = 0; i < size; ++i)
      for (int j = i + 1; j < size; ++j)
        edges.push_back({std::uint32_t(g * size + i), std::uint32_t(g * size + j), 1.0});
    const int next = (g + 1) % groups;
    edges.push_back({std::uint32_t(g * size), std::uint32_t(next * size + 1), 1.0});
    edges.push_back({std::uint32_t(g * size + 2), std::uint32_t(next * size + 3), 1.0});
  }
  const std::vector<std::uint32_t> labels = louvainCommunities(groups * size, edges);
  std::vector<std::int32_t> found(labels.begin(), labels.end()), truth;
  for (int g = 0; g < groups; ++g)
    for (int i = 0; i < size; ++i) truth.push_back(g);
  EXPECT_DOUBLE_EQ(adjustedRandIndex(found, truth), 1.0);
}

TEST(AdjustedRandIndex, KnownValues) {
  EXPECT_DOUBLE_EQ(adjustedRandIndex({0, 0, 1, 1}, {5, 5, 7, 7}), 1.0);
  // Classic example: ARI of these two labelings is 0.24242...
  EXPECT_NEAR(adjustedRandIndex({0, 0, 0, 1, 1, 1}, {0, 0, 1, 1, 2, 2}), 0.242424, 1e-5);
  EXPECT_NEAR(adjustedRandIndex({0, 0, -1, 1, 1}, {3, 3, 9, 4, 4}), 1.0, 1e-12);
}

}  // namespace
}  // namespace plumb
