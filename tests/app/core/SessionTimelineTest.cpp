// A session's frames placed with its registration: path, frustum and the points a frame saw.

#include "core/SessionTimeline.h"

#include <gtest/gtest.h>

namespace {

TEST(SessionTimeline, PlacesFramesWithThePoseInTheMeshFrame) {
  auto recording = std::make_shared<plumb::Recording>();
  recording->lut.assign(320 * 288, Eigen::Vector3f(0, 0, 1));
  plumb::DepthFrame frame;
  frame.depthMm.assign(320 * 288, 0);
  frame.depthMm[2] = 2000;  // one pixel sees 2 m ahead
  frame.rig2world.topRightCorner<3, 1>() = Eigen::Vector3d(1, 0, 0);
  recording->frames = {frame, frame};
  recording->frames[1].rig2world.topRightCorner<3, 1>() = Eigen::Vector3d(2, 0, 0);
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topRightCorner<3, 1>() = Eigen::Vector3d(10, 0, 0);  // BIM = world + 10 m in x
  const plumb::SessionTimeline timeline(recording, pose, plumb::Vec3d(5, 0, 0));
  ASSERT_EQ(timeline.frames(), 2u);
  EXPECT_LT((timeline.path()[0] - plumb::Vec3f(6, 0, 0)).norm(), 1e-5f);
  EXPECT_LT((timeline.path()[1] - plumb::Vec3f(7, 0, 0)).norm(), 1e-5f);
  const plumb::TimelineFrame f = timeline.frame(0);
  ASSERT_EQ(f.points.size(), 1u);
  EXPECT_LT((f.points[0] - plumb::Vec3f(6, 0, 2)).norm(), 1e-5f);
  EXPECT_LT((f.farCorners[0] - plumb::Vec3f(6, 0, 3.5f)).norm(), 1e-5f);
  EXPECT_THROW(timeline.frame(2), std::exception);
}

}  // namespace
