// RANSAC and ICP on a synthetic room cloud with a known pose: recovery, convergence from low,
// medium and high initial errors, and the same result at any thread count.

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <random>

#include "headset/registration/Icp.h"
#include "headset/registration/Ransac.h"

namespace plumb {
namespace {

/// Points on the inside of a 6 x 4 x 2.8 m room with a column and a table: planes in every
/// direction, so the pose is fully determined. Normals point into the room.
void roomCloud(std::vector<Vec3f>& points, std::vector<Vec3f>& normals) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  const auto face = [&](Vec3f origin, Vec3f a, Vec3f b, Vec3f n, int count) {
    for (int k = 0; k < count; ++k) {
      points.push_back(origin + u(rng) * a + u(rng) * b);
      normals.push_back(n);
    }
  };
  face({0, 0, 0}, {6, 0, 0}, {0, 4, 0}, {0, 0, 1}, 3000);
  face({0, 0, 2.8f}, {6, 0, 0}, {0, 4, 0}, {0, 0, -1}, 3000);
  face({0, 0, 0}, {6, 0, 0}, {0, 0, 2.8f}, {0, 1, 0}, 2000);
  face({0, 4, 0}, {6, 0, 0}, {0, 0, 2.8f}, {0, -1, 0}, 2000);
  face({0, 0, 0}, {0, 4, 0}, {0, 0, 2.8f}, {1, 0, 0}, 1500);
  face({6, 0, 0}, {0, 4, 0}, {0, 0, 2.8f}, {-1, 0, 0}, 1500);
  face({1.5f, 1, 0}, {0, 0.4f, 0}, {0, 0, 2.8f}, {-1, 0, 0}, 300);  // column
  face({1.9f, 1, 0}, {0, 0.4f, 0}, {0, 0, 2.8f}, {1, 0, 0}, 300);
  face({1.5f, 1, 0}, {0.4f, 0, 0}, {0, 0, 2.8f}, {0, -1, 0}, 300);
  face({4, 2.5f, 0.75f}, {1.2f, 0, 0}, {0, 0.8f, 0}, {0, 0, 1}, 500);  // table top
}

Eigen::Matrix4f poseOf(float yawDeg, Vec3f t, float tiltDeg = 0) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = (Eigen::AngleAxisf(yawDeg * 3.14159265f / 180, Vec3f::UnitZ()) *
                             Eigen::AngleAxisf(tiltDeg * 3.14159265f / 180, Vec3f::UnitX()))
                                .toRotationMatrix();
  m.topRightCorner<3, 1>() = t;
  return m;
}

Vec3f apply(const Eigen::Matrix4f& m, const Vec3f& p) {
  return m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>();
}

struct Errors {
  float translationM;
  float rotationDeg;
};

Errors errorsOf(const Eigen::Matrix4f& estimate, const Eigen::Matrix4f& truth) {
  const Eigen::Matrix4f d = estimate * truth.inverse();
  return {d.topRightCorner<3, 1>().norm(),
          Eigen::AngleAxisf(Eigen::Matrix3f(d.topLeftCorner<3, 3>())).angle() * 180 / 3.14159265f};
}

/// The source is the target moved by the inverse of `truth` (target <- source is `truth`),
/// with 5 mm of noise.
void makeSource(const std::vector<Vec3f>& target, const Eigen::Matrix4f& truth,
                std::vector<Vec3f>& source) {
  std::mt19937 rng(9);
  std::normal_distribution<float> noise(0, 0.005f);
  const Eigen::Matrix4f inverse = truth.inverse();
  source.clear();
  for (const Vec3f& p : target)
    source.push_back(apply(inverse, p) + Vec3f(noise(rng), noise(rng), noise(rng)));
}

TEST(Icp, ConvergesFromLowMediumAndHighInitialErrors) {
  std::vector<Vec3f> target, normals, source;
  roomCloud(target, normals);
  const Eigen::Matrix4f truth = poseOf(30, {2, -1, 0.3f});
  makeSource(target, truth, source);
  IcpOptions options;
  options.phases = multiScalePhases(0.075f);
  struct Start {
    const char* name;
    Eigen::Matrix4f offset;
  };
  for (const Start& s : {Start{"low", poseOf(1, {0.03f, 0.02f, 0.01f})},
                         Start{"medium", poseOf(4, {0.12f, -0.08f, 0.04f}, 1)},
                         Start{"high", poseOf(8, {0.25f, 0.15f, -0.05f}, 2)}}) {
    const IcpResult r = icpPointToPlane(source, target, normals, s.offset * truth, options);
    const Errors e = errorsOf(r.transform, truth);
    std::printf("%s start: %.4f m %.3f deg after %d iterations, fitness %.3f rmse %.4f\n", s.name,
                e.translationM, e.rotationDeg, r.iterations, r.fitness, r.inlierRmse);
    EXPECT_LT(e.translationM, 0.01f) << s.name;
    EXPECT_LT(e.rotationDeg, 0.2f) << s.name;
  }
}

TEST(Ransac, RecoversTheYawPoseAmongOutliersTheSameAtAnyThreadCount) {
  std::vector<Vec3f> target, normals, source;
  roomCloud(target, normals);
  const Eigen::Matrix4f truth = poseOf(-70, {3, 5, 1.2f});
  makeSource(target, truth, source);
  std::vector<Vec3f> sourceNormals;
  const Eigen::Matrix3f back = truth.topLeftCorner<3, 3>().transpose();
  for (const Vec3f& n : normals) sourceNormals.push_back(back * n);
  // 300 true correspondences and 2700 random ones (10 % inliers).
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::uint32_t> any(0, std::uint32_t(target.size() - 1));
  std::vector<Correspondence> matches;
  for (int k = 0; k < 3000; ++k) {
    const std::uint32_t s = any(rng);
    matches.push_back({s, k % 10 == 0 ? s : any(rng)});
  }
  RansacOptions options;
  options.iterations = 20000;
  options.inlierDistanceM = 0.05f;
  options.seed = 11;
  std::vector<RansacResult> results;
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    std::size_t(threads));
    results.push_back(ransacYaw(source, sourceNormals, target, normals, matches, options));
  }
  const RansacResult& r = results[0];
  const Errors e = errorsOf(r.best.pose.matrix(), truth);
  std::printf("RANSAC: %u inliers, %.4f m %.3f deg, %llu hypotheses scored\n", r.best.inliers,
              e.translationM, e.rotationDeg, static_cast<unsigned long long>(r.hypothesesScored));
  EXPECT_GE(r.best.inliers, 250u);
  EXPECT_LT(e.translationM, 0.05f);
  EXPECT_LT(e.rotationDeg, 1.0f);
  EXPECT_EQ(results[1].best.inliers, r.best.inliers);
  EXPECT_EQ(results[1].best.pose.yawRad, r.best.pose.yawRad);
  EXPECT_EQ(results[1].best.pose.translation, r.best.pose.translation);
  EXPECT_EQ(results[1].hypothesesScored, r.hypothesesScored);
}

}  // namespace
}  // namespace plumb
