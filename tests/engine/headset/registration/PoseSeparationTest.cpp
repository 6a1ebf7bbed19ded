// The one rule for "distinct pose": at its thresholds, compared where the headset is (so a
// world origin far away changes nothing), the same for yaw poses and matrices, and symmetric.

#include <gtest/gtest.h>

#include <random>

#include "headset/registration/PoseSeparation.h"
#include "headset/registration/Ransac.h"

namespace plumb {
namespace {

Eigen::Matrix4f poseOf(const Eigen::Matrix3f& rotation, const Vec3f& translation) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Eigen::Matrix3f turn(float rad, const Vec3f& axis) {
  return Eigen::AngleAxisf(rad, axis.normalized()).toRotationMatrix();
}

TEST(PoseSeparation, TranslationThresholdInEveryDirection) {
  const PoseSeparation s;  // 0.25 m, 0.1 rad
  const Eigen::Matrix4f a = Eigen::Matrix4f::Identity();
  for (const Vec3f& dir : {Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(0, 0, 1), Vec3f(1, -2, 3)}) {
    const Vec3f u = dir.normalized();
    EXPECT_FALSE(distinctPoses(a, poseOf(Eigen::Matrix3f::Identity(), 0.24f * u), s));
    EXPECT_TRUE(distinctPoses(a, poseOf(Eigen::Matrix3f::Identity(), 0.26f * u), s));
  }
}

TEST(PoseSeparation, RotationThresholdAboutAnyAxis) {
  const PoseSeparation s;
  const Eigen::Matrix4f a = Eigen::Matrix4f::Identity();
  for (const Vec3f& axis : {Vec3f(0, 0, 1), Vec3f(1, 0, 0), Vec3f(1, 1, 1)}) {
    EXPECT_FALSE(distinctPoses(a, poseOf(turn(0.09f, axis), Vec3f::Zero()), s));
    EXPECT_TRUE(distinctPoses(a, poseOf(turn(0.11f, axis), Vec3f::Zero()), s));
  }
}

TEST(PoseSeparation, ComparedWhereTheHeadsetIsNotAtTheFramesOrigin) {
  // The world origin 30 m from the headset: two poses 0.05 rad apart about the headset move
  // the origin by 1.5 m, but the headset not at all.
  const PoseSeparation s{0.25f, 0.1f};
  const Vec3f headset(30, -4, 1.6f);
  const Eigen::Matrix4f a = poseOf(turn(2.39f, Vec3f::UnitZ()), Vec3f(5, 7, 0));
  const Eigen::Matrix4f about =
      poseOf(turn(0.05f, Vec3f::UnitZ()), Vec3f::Zero());  // a small turn at the headset
  const Vec3f atA = a.topLeftCorner<3, 3>() * headset + a.topRightCorner<3, 1>();
  Eigen::Matrix4f shiftTo = Eigen::Matrix4f::Identity(), shiftBack = Eigen::Matrix4f::Identity();
  shiftTo.topRightCorner<3, 1>() = -atA;
  shiftBack.topRightCorner<3, 1>() = atA;
  const Eigen::Matrix4f b = shiftBack * about * shiftTo * a;
  EXPECT_TRUE(distinctPoses(a, b, s));            // at the origin: 1.5 m apart
  EXPECT_FALSE(distinctPoses(a, b, s, headset));  // at the headset: the same pose
}

TEST(PoseSeparation, TheSameForAnyCommonMotionOfBothPoses) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  const PoseSeparation s;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix4f a =
        poseOf(turn(3 * u(rng), Vec3f(u(rng), u(rng), 1)), Vec3f(40 * u(rng), 40 * u(rng), u(rng)));
    const Eigen::Matrix4f b = poseOf(turn(0.2f * u(rng), Vec3f(u(rng), u(rng), 1)),
                                     Vec3f(0.4f * u(rng), 0.4f * u(rng), 0.1f * u(rng))) *
                              a;
    const Eigen::Matrix4f common =
        poseOf(turn(3 * u(rng), Vec3f::UnitZ()), Vec3f(30 * u(rng), 30 * u(rng), u(rng)));
    const Vec3f at(5 * u(rng), 5 * u(rng), 1.5f);
    EXPECT_EQ(distinctPoses(a, b, s, at), distinctPoses(common * a, common * b, s, at));
    EXPECT_EQ(distinctPoses(a, b, s, at), distinctPoses(b, a, s, at));
  }
}

TEST(PoseSeparation, YawPosesFollowTheSameRuleAsTheirMatrices) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  const PoseSeparation s{0.5f, 0.35f};
  int distinct = 0;
  for (int trial = 0; trial < 500; ++trial) {
    YawPose a, b;
    a.yawRad = 3.14159f * u(rng);  // pairs across the +-pi seam too
    a.translation = Vec3f(20 * u(rng), 20 * u(rng), u(rng));
    b.yawRad = a.yawRad + 0.5f * u(rng);
    if (b.yawRad > 3.14159f) b.yawRad -= 6.28318f;
    b.translation = a.translation + Vec3f(0.5f * u(rng), 0.5f * u(rng), 0.1f * u(rng));
    const Vec3f at(u(rng), u(rng), 1.6f);
    const bool byYaw = distinctPoses(a, b, s, at);
    EXPECT_EQ(byYaw, distinctPoses(a.matrix(), b.matrix(), s, at)) << trial;
    distinct += byYaw ? 1 : 0;
  }
  EXPECT_GT(distinct, 50);  // both outcomes are exercised
  EXPECT_LT(distinct, 450);
}

}  // namespace
}  // namespace plumb
