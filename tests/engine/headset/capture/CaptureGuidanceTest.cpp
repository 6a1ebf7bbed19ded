// What a capture misses, told from where the wearer looks now: the widest run of empty heading
// sectors, wrapped around the circle, and the turn to it, left positive.

#include <gtest/gtest.h>

#include "headset/capture/CaptureGuidance.h"

namespace plumb {
namespace {

/// Twelve 30-degree sectors: `covered` ones full, the others empty; gaze at `lastDeg`.
FusedScan scanWith(const std::vector<int>& covered, double lastDeg) {
  FusedScan f;
  f.pointsPerSector.assign(12, 0);
  for (int s : covered) f.pointsPerSector[std::size_t(s)] = 5000;
  f.lastGazeHeadingDeg = lastDeg;
  return f;
}

TEST(CaptureGuidance, NothingMissingNothingToSay) {
  EXPECT_FALSE(widestMissingView(scanWith({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 0), 2000));
  EXPECT_EQ(captureGuidance(scanWith({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 0)), "");
  EXPECT_FALSE(widestMissingView(scanWith({}, 0), 2000));  // nothing seen: no direction to give
}

TEST(CaptureGuidance, AHalfTurnMissesTheOtherHalf) {
  // Sectors 0..5 (headings -15..165) seen, ending at 150: the missing half is centred on 255,
  // 105 degrees further round to the left (headings grow to the left).
  const std::optional<MissingView> view =
      widestMissingView(scanWith({0, 1, 2, 3, 4, 5}, 150), 2000);
  ASSERT_TRUE(view);
  EXPECT_DOUBLE_EQ(view->widthDeg, 180);
  EXPECT_DOUBLE_EQ(view->centreDeg, 255);
  EXPECT_DOUBLE_EQ(view->turnDeg, 105);
  EXPECT_EQ(guidanceText(*view),
            "turn left about 110 degrees and look at the walls there (180 degrees of the room "
            "are not scanned yet)");
}

TEST(CaptureGuidance, TheRunWrapsAroundZeroAndTheTurnTakesTheShortWay) {
  // Sectors 10, 11, 0, 1 missing (headings 285..45), looking at 180: centre 345, a turn of
  // 165 to the left; looking at 120 instead, the centre is 135 to the right.
  const std::vector<int> covered{2, 3, 4, 5, 6, 7, 8, 9};
  std::optional<MissingView> view = widestMissingView(scanWith(covered, 180), 2000);
  ASSERT_TRUE(view);
  EXPECT_DOUBLE_EQ(view->widthDeg, 120);
  EXPECT_DOUBLE_EQ(view->centreDeg, 345);
  EXPECT_DOUBLE_EQ(view->turnDeg, 165);
  view = widestMissingView(scanWith(covered, 120), 2000);
  EXPECT_DOUBLE_EQ(view->turnDeg, -135);
  EXPECT_EQ(guidanceText(*view).rfind("turn right about 140 degrees", 0), 0u)
      << guidanceText(*view);
}

TEST(CaptureGuidance, TheWidestOfSeveralGapsAndWhatIsBehind) {
  // Gaps {2} and {6, 7, 8}: the wider is centred on 210; looking at 30, it is behind.
  const std::optional<MissingView> view =
      widestMissingView(scanWith({0, 1, 3, 4, 5, 9, 10, 11}, 30), 2000);
  ASSERT_TRUE(view);
  EXPECT_DOUBLE_EQ(view->widthDeg, 90);
  EXPECT_DOUBLE_EQ(view->centreDeg, 210);
  EXPECT_EQ(guidanceText(*view).rfind("turn around and look at the walls behind you", 0), 0u);
}

}  // namespace
}  // namespace plumb
