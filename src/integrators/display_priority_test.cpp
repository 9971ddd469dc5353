// The display preset's ranking (integrators/display_priority.h) on hand-computed values.
#include "integrators/display_priority.h"

#include <gtest/gtest.h>

#include <cmath>

#include "image/image.h"

namespace entropic {
namespace {

ValueStats stats_of(std::initializer_list<double> values) {
  ValueStats v;
  for (double x : values) v.add(x);
  return v;
}

TEST(DisplayPriority, RobustMeanDropsTheLargestValue) {
  EXPECT_DOUBLE_EQ(robust_mean(stats_of({1, 2, 3, 10})), 2);  // (16 - 10) / 3
  EXPECT_DOUBLE_EQ(robust_mean(stats_of({5})), 5);
  EXPECT_DOUBLE_EQ(robust_mean(ValueStats{}), 0);
}

TEST(DisplayPriority, SlopeOfTheFilmsResponse) {
  EXPECT_FLOAT_EQ(display_slope(0.001f, 1), 12.92f);  // sRGB's linear segment
  EXPECT_NEAR(display_slope(0.5f, 1), 0.658631f, 1e-5f);
  // Exposure 2: the film shows 2 L, so the slope is 2 srgb'(2 L).
  EXPECT_NEAR(display_slope(0.25f, 2), 2 * 0.658631f, 2e-5f);
  // At or above display white nothing changes on screen.
  EXPECT_EQ(display_slope(0.5f, 2), 0);
  EXPECT_EQ(display_slope(3, 1), 0);
}

// A 3x3 image; every pixel's luminance is 0.001, so slope = 12.92 throughout.
TEST(DisplayPriority, PoolsTheNeighbourhoodWithTheOwnPixelAtOneEighth) {
  const ValueStats dark = stats_of({0.001, 0.001});
  const double s = std::sqrt(12.92 * 12.92 + 0.01);  // the slope with the linear weight
  DisplayPriority p(3, 3, 1, 0, 16);  // count power 0: the spread is slope * value
  for (int i = 0; i < 9; ++i) p.record(i, 1, 2, dark);
  p.freeze();
  p.record(0, 2, 2, dark);  // corner
  p.record(4, 8, 2, dark);  // centre
  // Centre: 7 neighbours of spread^2 s^2, the corner 4 s^2, itself 64 s^2 at weight 1/8:
  // sqrt((7 + 4 + 8) s^2 / 8.125) / n.
  EXPECT_NEAR(p.priority(4, 2), std::sqrt(19 / 8.125) * s / 2, 1e-4);
  // Corner: neighbours 1, 3 (s^2) and 4 (64 s^2), itself 4 s^2 / 8: sqrt(66.5 / 3.125) s / n.
  EXPECT_NEAR(p.priority(0, 4), std::sqrt(66.5 / 3.125) * s / 4, 1e-4);
  // The 1/n makes it fall with the pixel's own count.
  EXPECT_LT(p.priority(4, 3), p.priority(4, 2));
}

// Tiles of 2 x 2 in a 3 x 1 image: pixels 0 and 1 share a tile, pixel 2 is alone. After
// freeze(), pixel 1 sees pixel 2 as it was then, and pixel 0 as it is now.
TEST(DisplayPriority, AfterFreezeAnotherTilesNeighbourCountsAsItWas) {
  const ValueStats dark = stats_of({0.001, 0.001});
  const double s = std::sqrt(12.92 * 12.92 + 0.01);
  DisplayPriority p(3, 1, 1, 0, 2);
  for (int i = 0; i < 3; ++i) p.record(i, 1, 2, dark);
  p.freeze();
  p.record(0, 2, 2, dark);
  p.record(2, 3, 2, dark);
  // Pixel 1: neighbour 0 now (4 s^2), neighbour 2 frozen (s^2), itself s^2 / 8, n = 1.
  EXPECT_NEAR(p.priority(1, 1), std::sqrt((4 + 1 + 0.125) / 2.125) * s, 1e-4);
  // Pixel 2 reads its own spread live (9 s^2 / 8) and pixel 1 (another tile) as frozen.
  EXPECT_NEAR(p.priority(2, 1), std::sqrt((1 + 9 * 0.125) / 1.125) * s, 1e-4);
}

TEST(DisplayPriority, CountPowerTakesTheCriterionsOwnFallOut) {
  const ValueStats dark = stats_of({0.001, 0.001});
  DisplayPriority p(1, 1, 1, 1, 16);  // a lone pixel is its own neighbourhood
  p.record(0, 0.5f, 4, dark);     // a (1/n)-weighted value of 0.5 at n = 4: spread 2 * slope
  p.freeze();
  EXPECT_NEAR(p.priority(0, 4), std::sqrt(12.92 * 12.92 + 0.01) * 2 / 4, 1e-5);
}

// Above white only the linear error counts, with weight sqrt(0.01).
TEST(DisplayPriority, WhitePixelsCountOnlyTheirLinearError) {
  DisplayPriority p(1, 1, 1, 0, 16);
  p.record(0, 1, 4, stats_of({2, 3, 2, 50}));  // robust mean 7/3, above white
  p.freeze();
  EXPECT_NEAR(p.priority(0, 4), 0.1 / 4, 1e-6);
}

}  // namespace
}  // namespace entropic
