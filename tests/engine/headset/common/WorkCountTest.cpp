// The engine's count of its work (WorkCount.h): every thread's counts summed, each kind apart,
// and the queries a grid answers counted where it answers them.

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "headset/common/WorkCount.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

TEST(WorkCount, SumsEveryThreadsCountsOfEachKind) {
  const WorkTally before = workSoFar();
  std::vector<std::thread> threads;
  threads.reserve(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([] {
      for (int i = 0; i < 1000; ++i) countWork(Work::FeatureQueries, 3);
    });
  for (std::thread& t : threads) t.join();  // finished threads' work still counts
  const WorkTally done = workSoFar() - before;
  EXPECT_EQ(done[Work::FeatureQueries], 12000u);
  EXPECT_EQ(done[Work::Hypotheses], 0u);
  EXPECT_EQ(done[Work::FusedPixels], 0u);
}

TEST(WorkCount, CountsEachQueryAGridAnswers) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);
  std::vector<Vec3f> points(2000);
  for (Vec3f& p : points) p = Vec3f(u(rng), u(rng), u(rng));
  const RadiusGrid grid(points, 0.1f);
  const WorkTally before = workSoFar();
  std::vector<Neighbor> found;
  for (int q = 0; q < 100; ++q) grid.search(points[std::size_t(q)], 0.1f, 0, found);
  for (int q = 0; q < 50; ++q) static_cast<void>(grid.anyWithin(points[std::size_t(q)], 0.05f));
  EXPECT_EQ((workSoFar() - before)[Work::NeighbourQueries], 150u);
}

TEST(WorkCount, NamesEachKind) {
  EXPECT_STREQ(workName(Work::FusedPixels), "fusedPixels");
  EXPECT_STREQ(workName(Work::NeighbourQueries), "neighbourQueries");
  EXPECT_STREQ(workName(Work::Hypotheses), "hypotheses");
}

}  // namespace
}  // namespace plumb
