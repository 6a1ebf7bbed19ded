// Manual alignment's pose arithmetic: a nudge turns about the vertical through a pivot, then
// shifts, in the BIM frame.

#include <gtest/gtest.h>

#include "core/ReviewJob.h"

namespace {

TEST(NudgedPose, TurnsAboutThePivotThenShifts) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.3, plumb::Vec3d::UnitY()).toRotationMatrix();
  pose.topRightCorner<3, 1>() = plumb::Vec3d(10, 20, 3);
  const plumb::Vec3d pivot(11, 19, 1.5);
  // Yaw only: the pivot stays where it is; a point 1 m east of it turns to 1 m north.
  const Eigen::Matrix4d turned = plumb::nudgedPose(pose, plumb::Vec3d::Zero(), 90, pivot);
  const Eigen::Matrix4d delta = turned * pose.inverse();
  EXPECT_LT((delta * pivot.homogeneous() - pivot.homogeneous()).norm(), 1e-12);
  const plumb::Vec3d east = pivot + plumb::Vec3d::UnitX();
  EXPECT_LT(((delta * east.homogeneous()).head<3>() - (pivot + plumb::Vec3d::UnitY())).norm(),
            1e-12);
  // Shift only: every point moves by the translation.
  const Eigen::Matrix4d shifted =
      plumb::nudgedPose(pose, plumb::Vec3d(0.02, -0.01, 0.005), 0, pivot);
  EXPECT_LT((shifted.topRightCorner<3, 1>() - pose.topRightCorner<3, 1>() -
             plumb::Vec3d(0.02, -0.01, 0.005))
                .norm(),
            1e-12);
  EXPECT_LT((shifted.topLeftCorner<3, 3>() - pose.topLeftCorner<3, 3>()).norm(), 1e-12);
}

TEST(NudgedPose, SixDegreesOfFreedomTiltAboutThePivotToo) {
  const Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  const plumb::Vec3d pivot(1, 2, 1.5);
  // Pitch 90 degrees about BIM X through the pivot: a point 1 m north of it goes 1 m up.
  const Eigen::Matrix4d pitched = plumb::nudgedPose(pose, plumb::Vec3d::Zero(), 0, pivot, 90, 0);
  const plumb::Vec3d north = pivot + plumb::Vec3d::UnitY();
  EXPECT_LT(((pitched * north.homogeneous()).head<3>() - (pivot + plumb::Vec3d::UnitZ())).norm(),
            1e-12);
  // Roll 90 degrees about BIM Y: a point 1 m up goes 1 m east.
  const Eigen::Matrix4d rolled = plumb::nudgedPose(pose, plumb::Vec3d::Zero(), 0, pivot, 0, 90);
  const plumb::Vec3d up = pivot + plumb::Vec3d::UnitZ();
  EXPECT_LT(((rolled * up.homogeneous()).head<3>() - (pivot + plumb::Vec3d::UnitX())).norm(),
            1e-12);
}

}  // namespace
