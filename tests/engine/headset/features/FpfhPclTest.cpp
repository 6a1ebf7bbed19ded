// Plumb's FPFH against PCL 1.13's FPFHEstimation, the reference implementation, on the same
// points and normals: a synthetic room corner and the real 3DMatch scan.

#include <gtest/gtest.h>

#include <pcl/features/fpfh.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <random>

#include "TestSupport.h"
#include "headset/features/Fpfh.h"
#include "headset/features/Normals.h"
#include "headset/spatial/VoxelDecimation.h"

namespace plumb {
namespace {

struct Comparison {
  double meanAbs = 0;  ///< Mean absolute bin difference (bins sum to 300 per point).
  double within = 0;   ///< Share of points whose L1 difference is under 1 (of 300).
  std::size_t points = 0;
};

Comparison compareWithPcl(const std::vector<Vec3f>& points, const std::vector<Vec3f>& normals,
                          float radius) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr cloudNormals(new pcl::PointCloud<pcl::Normal>);
  for (std::size_t i = 0; i < points.size(); ++i) {
    cloud->push_back(pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z()));
    cloudNormals->push_back(pcl::Normal(normals[i].x(), normals[i].y(), normals[i].z()));
  }
  pcl::FPFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> estimation;
  estimation.setInputCloud(cloud);
  estimation.setInputNormals(cloudNormals);
  estimation.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  estimation.setRadiusSearch(radius);
  pcl::PointCloud<pcl::FPFHSignature33> reference;
  estimation.compute(reference);

  const std::vector<float> ours = computeFpfh(points, normals, FpfhOptions{radius});
  Comparison c;
  c.points = points.size();
  std::size_t close = 0;
  double total = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double l1 = 0;
    for (int b = 0; b < kFpfhBins; ++b) {
      const float theirs =
          std::isfinite(reference[i].histogram[b]) ? reference[i].histogram[b] : 0.0f;
      l1 += std::abs(double(ours[i * kFpfhBins + b]) - theirs);
    }
    total += l1;
    close += l1 < 1.0 ? 1 : 0;
  }
  c.meanAbs = total / double(points.size() * kFpfhBins);
  c.within = double(close) / double(points.size());
  return c;
}

TEST(FpfhAgainstPcl, SyntheticCornerWithNoise) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.003f);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);
  std::vector<Vec3f> raw;
  for (int i = 0; i < 30000; ++i) {
    const float a = u(rng), b = u(rng);
    switch (i % 3) {
      case 0:
        raw.emplace_back(a, b, noise(rng));
        break;
      case 1:
        raw.emplace_back(a, noise(rng), b);
        break;
      default:
        raw.emplace_back(noise(rng), a, b);
        break;
    }
  }
  std::vector<Vec3f> points;
  for (std::uint32_t k : voxelDecimate(raw, 0.05f)) points.push_back(raw[k]);
  const std::vector<Vec3f> views(points.size(), Vec3f(1.0f, 1.0f, 1.0f));
  const NormalEstimate normals = estimateNormals(points, views, NormalOptions{0.1f, 30});
  const Comparison c = compareWithPcl(points, normals.normals, 0.25f);
  EXPECT_LT(c.meanAbs, 0.01) << "mean |difference| per bin";
  EXPECT_GT(c.within, 0.99) << "share of points matching PCL within L1 < 1 of 300";
}

TEST(FpfhAgainstPcl, Real3DMatchScan) {
  PLUMB_REQUIRE_SHARED(path, "scans/3dmatch/cloud_bin_2.ply");
  pcl::PointCloud<pcl::PointXYZ> scan;
  ASSERT_EQ(pcl::io::loadPLYFile(path, scan), 0);
  std::vector<Vec3f> raw;
  for (const auto& p : scan) raw.emplace_back(p.x, p.y, p.z);
  std::vector<Vec3f> points;
  for (std::uint32_t k : voxelDecimate(raw, 0.05f)) points.push_back(raw[k]);
  ASSERT_GT(points.size(), 5000u);
  Vec3f centre = Vec3f::Zero();
  for (const Vec3f& p : points) centre += p;
  centre /= float(points.size());
  const std::vector<Vec3f> views(points.size(), centre);
  const NormalEstimate normals = estimateNormals(points, views, NormalOptions{0.1f, 30});
  const Comparison c = compareWithPcl(points, normals.normals, 0.25f);
  std::printf("3DMatch: %zu points, mean |diff| per bin %.5f, %.2f%% within L1 < 1\n", c.points,
              c.meanAbs, 100 * c.within);
  EXPECT_LT(c.meanAbs, 0.01);
  EXPECT_GT(c.within, 0.99);
}

}  // namespace
}  // namespace plumb
