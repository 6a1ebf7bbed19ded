// A walk's tracking read from its poses alone (WalkOdometry.h): the distance walked, and every
// break (a gap in the frames, a step or a turn no head makes) found where it is, with why.

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "TestSupport.h"
#include "headset/capture/RecordingReader.h"
#include "headset/capture/RecordingWriter.h"
#include "headset/registration/WalkOdometry.h"

namespace plumb {
namespace {

constexpr std::uint64_t kStart = 134'100'000'000'000'000ull;
constexpr std::uint64_t kFrame = 2'000'000ull;  // 0.2 s, 5 Hz

/// A walk along world -Z at 1 m/s, a frame every 0.2 s, with what `change` does to frame `f`'s
/// time and pose; written to `folder` and opened.
template <typename Change>
RecordingReader walk(const std::string& folder, std::size_t frames, Change change) {
  std::vector<Eigen::Vector3f> lut(std::size_t(kLongThrowWidth) * kLongThrowHeight,
                                   Eigen::Vector3f::UnitZ());
  RecordingWriter writer(folder, lut, Eigen::Matrix4d::Identity());
  DepthFrame frame;
  frame.depthMm.assign(lut.size(), 0);
  std::uint64_t stamp = kStart;
  for (std::size_t f = 0; f < frames; ++f) {
    frame.timestamp = stamp;
    frame.rig2world = Eigen::Matrix4d::Identity();
    frame.rig2world(2, 3) = -0.2 * double(f);
    change(f, frame);
    writer.add(frame);
    stamp = frame.timestamp + kFrame;
  }
  writer.finish();
  return RecordingReader(folder);
}

TEST(WalkOdometry, CountsTheDistanceWalkedWithoutBreaks) {
  test::TempDir dir;
  const WalkOdometry odo = walkOdometry(walk(dir.file("w"), 51, [](std::size_t, DepthFrame&) {}));
  EXPECT_TRUE(odo.breaks.empty());
  EXPECT_NEAR(odo.walkedM.back(), 10.0, 1e-9);
  EXPECT_NEAR(odo.frameIntervalS, 0.2, 1e-9);
  EXPECT_EQ(odo.sinceBreak(50), 0u);
}

TEST(WalkOdometry, FindsAGapAJumpAndATurnNoHeadMakes) {
  test::TempDir dir;
  const WalkOdometry odo = walkOdometry(walk(dir.file("w"), 60, [](std::size_t f, DepthFrame& d) {
    if (f == 10) d.timestamp += 10 * kFrame;  // tracking lost for 2.2 s
    if (f >= 25) d.rig2world(0, 3) += 1.5;    // found again 1.5 m aside
    if (f >= 40)                              // and turned 90 degrees in one frame
      d.rig2world.topLeftCorner<3, 3>() =
          Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  }));
  ASSERT_EQ(odo.breaks.size(), 3u);
  EXPECT_EQ(odo.breaks[0].frame, 10u);
  EXPECT_NE(odo.breaks[0].why.find("tracking lost for 2.2 s"), std::string::npos)
      << odo.breaks[0].why;
  EXPECT_EQ(odo.breaks[1].frame, 25u);
  EXPECT_NE(odo.breaks[1].why.find("moved 1.5 m in 0.2 s"), std::string::npos) << odo.breaks[1].why;
  EXPECT_EQ(odo.breaks[2].frame, 40u);
  EXPECT_NE(odo.breaks[2].why.find("turned 90.0 degrees"), std::string::npos) << odo.breaks[2].why;
  EXPECT_EQ(odo.sinceBreak(9), 0u);
  EXPECT_EQ(odo.sinceBreak(30), 25u);
  EXPECT_EQ(odo.sinceBreak(59), 40u);
  // The breaks' own steps are not walked: 60 frames, three steps left out.
  EXPECT_NEAR(odo.walkedM.back(), 0.2 * (59 - 3), 1e-9);
}

TEST(WalkOdometry, AWalkAtOneFrameASecondIsNotAGap) {
  test::TempDir dir;
  const WalkOdometry odo = walkOdometry(walk(dir.file("w"), 20, [](std::size_t f, DepthFrame& d) {
    d.timestamp = kStart + f * 5 * kFrame;  // 1 Hz
    d.rig2world(2, 3) = -1.0 * double(f);
  }));
  EXPECT_TRUE(odo.breaks.empty()) << odo.breaks.front().why;
  EXPECT_NEAR(odo.frameIntervalS, 1.0, 1e-9);
}

}  // namespace
}  // namespace plumb
