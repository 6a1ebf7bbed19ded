// RANSAC and ICP on a synthetic room cloud with a known pose: recovery, convergence from low,
// medium and high initial errors, the same result at any thread count, and hypotheses judged
// by the cloud's fitness rather than by their count of consistent matches.

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <random>

#include "headset/common/WorkCount.h"
#include "headset/registration/Icp.h"
#include "headset/registration/Ransac.h"
#include "headset/registration/Scoring.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

/// Points on the inside of a 6 x 4 x 2.8 m room with a column and a table: planes in every
/// direction, so the pose is fully determined. Normals point into the room.
void roomCloud(std::vector<Vec3f>& points, std::vector<Vec3f>& normals) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  const auto face = [&](const Vec3f& origin, const Vec3f& a, const Vec3f& b, const Vec3f& n,
                        int count) {
    for (int k = 0; k < count; ++k) {
      points.emplace_back(origin + u(rng) * a + u(rng) * b);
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

Eigen::Matrix4f poseOf(float yawDeg, const Vec3f& t, float tiltDeg = 0) {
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
    source.emplace_back(apply(inverse, p) + Vec3f(noise(rng), noise(rng), noise(rng)));
}

/// The room cloud (target) and the scan of it (source) for RANSAC: target <- source is `truth`.
struct Scene {
  std::vector<Vec3f> target, normals, source, sourceNormals;
};
Scene sceneAt(const Eigen::Matrix4f& truth) {
  Scene s;
  roomCloud(s.target, s.normals);
  makeSource(s.target, truth, s.source);
  const Eigen::Matrix3f back = truth.topLeftCorner<3, 3>().transpose();
  for (const Vec3f& n : s.normals) s.sourceNormals.emplace_back(back * n);
  return s;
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

// The scanned room was built with its east wall 4 cm further out (x = 6.04 instead of 6). Least
// squares splits the difference and pulls the pose east; with Geman-McClure weights at 1 cm
// the moved wall is an outlier and the pose stays on the rest of the room.
TEST(Icp, AWallBuiltOffIsAnOutlierWithRobustWeights) {
  std::vector<Vec3f> target, normals, built;
  roomCloud(target, normals);
  built = target;
  for (std::size_t i = 0; i < built.size(); ++i)
    if (normals[i].x() < -0.5f && built[i].x() > 5.9f) built[i].x() += 0.04f;  // the east wall
  const Eigen::Matrix4f truth = poseOf(30, {2, -1, 0.3f});
  std::vector<Vec3f> source;
  makeSource(built, truth, source);
  const Eigen::Matrix4f start = poseOf(1, {0.03f, 0.02f, 0.01f}) * truth;
  IcpOptions plain;
  plain.phases = multiScalePhases(0.075f);
  IcpOptions robust = plain;
  robust.robustScaleM = 0.01f;
  const Errors leastSquares =
      errorsOf(icpPointToPlane(source, target, normals, start, plain).transform, truth);
  const Errors weighted =
      errorsOf(icpPointToPlane(source, target, normals, start, robust).transform, truth);
  std::printf(
      "east wall 4 cm off: least squares %.1f mm %.3f deg, Geman-McClure %.1f mm %.3f deg\n",
      leastSquares.translationM * 1000, leastSquares.rotationDeg, weighted.translationM * 1000,
      weighted.rotationDeg);
  EXPECT_GT(leastSquares.translationM, 0.005f);  // the wall pulls it
  EXPECT_LT(weighted.translationM, 0.003f);
  EXPECT_LT(weighted.rotationDeg, 0.05f);
}

TEST(Ransac, RecoversTheYawPoseAmongOutliersTheSameAtAnyThreadCount) {
  const Eigen::Matrix4f truth = poseOf(-70, {3, 5, 1.2f});
  const Scene scene = sceneAt(truth);
  const std::vector<Vec3f>&target = scene.target, &normals = scene.normals;
  const std::vector<Vec3f>&source = scene.source, &sourceNormals = scene.sourceNormals;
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
  const WorkTally before = workSoFar();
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
  // The engine counts the hypotheses it scored, on whichever threads scored them.
  EXPECT_EQ((workSoFar() - before)[Work::Hypotheses], 2 * r.hypothesesScored);
}

TEST(Ransac, CloudFitnessPicksThePoseThatLaysTheScanOnTheModelOverOneWithMoreMatches) {
  const Eigen::Matrix4f truth = poseOf(-70, {3, 5, 1.2f});
  const Scene scene = sceneAt(truth);
  const std::vector<Vec3f>&target = scene.target, &normals = scene.normals;
  const std::vector<Vec3f>&source = scene.source, &sourceNormals = scene.sourceNormals;
  // A decoy: the truth turned a quarter about the room's centre. It lays the floor and the
  // ceiling on themselves but not the walls of this 6 x 4 m room.
  const Eigen::Matrix4f decoy = poseOf(90, {5, -1, 0}) * truth;
  const RadiusGrid model(target, 0.1f);
  // 40 true correspondences, and 120 floor and ceiling matches consistent with the decoy.
  std::vector<Correspondence> matches;
  for (std::uint32_t s = 0; s < 6000 && matches.size() < 120; s += 7) {
    std::vector<Neighbor> near;
    model.search(apply(decoy, source[s]), 0.08f, 1, near);
    if (!near.empty()) matches.push_back({s, near.front().index});
  }
  ASSERT_EQ(matches.size(), 120u);
  for (std::uint32_t s = 6001; s < target.size() && matches.size() < 160; s += 71)
    matches.push_back({s, s});
  ASSERT_EQ(matches.size(), 160u);

  RansacOptions options;
  options.iterations = 5000;
  options.inlierDistanceM = 0.1f;
  options.seed = 3;
  const RansacResult r = ransacYaw(source, sourceNormals, target, normals, matches, options);
  // Counting consistent matches, RANSAC prefers the decoy.
  ASSERT_LT(errorsOf(r.best.pose.matrix(), decoy).translationM, 0.1f);

  const VerifiedPoses verified = verifyHypotheses(
      r, source, target, matches, stridedSubset(source, 500), model, 0.1f, 8, options);
  const Errors e = errorsOf(verified.best.matrix(), truth);
  std::printf("verified pose: %.4f m %.3f deg from the truth\n", e.translationM, e.rotationDeg);
  EXPECT_LT(e.translationM, 0.05f);
  EXPECT_LT(e.rotationDeg, 1.0f);
  // The decoy stays as the runner-up, for the registration's same-room check.
  ASSERT_TRUE(verified.hasRunnerUp);
  EXPECT_LT(errorsOf(verified.runnerUp.matrix(), decoy).translationM, 0.1f);
}

}  // namespace
}  // namespace plumb
