// The one presentation of a review's deviations: a point with no element has no value (grey,
// not binned), values beyond the scale are counted apart, and the bins and colours are the
// same wherever they are drawn.

#include <gtest/gtest.h>

#include <cmath>

#include "report/ReviewPresentation.h"

namespace plumb {
namespace {

PointDeviation on(std::uint32_t element, float signedM) {
  PointDeviation d;
  d.element = element;
  d.signedM = signedM;
  return d;
}

TEST(ReviewPresentation, APointWithNoElementHasNoValueAndIsNotBinned) {
  PointDeviation clutter;  // no element: its signedM stays 0
  ASSERT_EQ(clutter.element, kNoElement);
  const std::vector<float> shown = shownDeviations({on(3, 0.004f), clutter, on(1, -0.012f)});
  ASSERT_EQ(shown.size(), 3u);
  EXPECT_FLOAT_EQ(shown[0], 0.004f);
  EXPECT_FALSE(hasDeviation(shown[1]));
  EXPECT_FLOAT_EQ(shown[2], -0.012f);
  const DeviationBins bins = binDeviations(shown);
  EXPECT_EQ(bins.binned(), 2u);
  EXPECT_EQ(bins.withoutElement, 1u);
  EXPECT_EQ(bins.beyond, 0u);
}

TEST(ReviewPresentation, BinsCoverTheRangeEquallyAndCountWhatLiesBeyond) {
  const DeviationBins bins =
      binDeviations({-0.049f, -0.0499f, 0.0f, 0.0249f, 0.0499f, 0.05f, 0.3f, -0.2f}, 0.05, 40);
  ASSERT_EQ(bins.counts.size(), 40u);
  EXPECT_EQ(bins.counts.front(), 2u);  // -50 to -47.5 mm
  EXPECT_EQ(bins.counts[20], 1u);      // 0 mm: the bin that starts at 0
  EXPECT_EQ(bins.counts[39], 1u);
  EXPECT_EQ(bins.beyond, 3u);  // +50 mm is past the last bin's end, and two far points
  EXPECT_EQ(bins.binned(), 5u);
  EXPECT_NEAR(bins.centreM(0), -0.04875, 1e-12);
  EXPECT_NEAR(bins.centreM(39), 0.04875, 1e-12);
}

TEST(ReviewPresentation, ColoursRunBlueGreenRedAndGreyOffTheScale) {
  const QColor grey(150, 150, 150);
  EXPECT_EQ(deviationColour(std::nan(""), 0.05), grey);
  EXPECT_EQ(deviationColour(0.051, 0.05), grey);
  EXPECT_EQ(deviationColour(-0.051, 0.05), grey);
  EXPECT_EQ(deviationColour(0.0, 0.0), grey);  // no scale
  const QColor behind = deviationColour(-0.05, 0.05), onIt = deviationColour(0, 0.05),
               front = deviationColour(0.05, 0.05);
  EXPECT_GT(behind.blue(), behind.red());
  EXPECT_GT(onIt.green(), onIt.red());
  EXPECT_GT(onIt.green(), onIt.blue());
  EXPECT_GT(front.red(), front.blue());
}

}  // namespace
}  // namespace plumb
