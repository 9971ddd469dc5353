#include "image/colormap.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/math.h"

namespace entropic {
namespace {

TEST(Colormap, EndsAndMonotoneLuminance) {
  EXPECT_EQ(thermal_colormap(0), RGB(0));
  EXPECT_EQ(thermal_colormap(1), RGB(1));
  EXPECT_EQ(thermal_colormap(-3), RGB(0));
  EXPECT_EQ(thermal_colormap(7), RGB(1));
  EXPECT_EQ(thermal_colormap(std::nanf("")), RGB(0));
  float previous = -1;
  for (int i = 0; i <= 1000; ++i) {
    float lum = thermal_colormap(i / 1000.0f).luminance();
    EXPECT_GT(lum, previous) << i;
    previous = lum;
  }
}

TEST(Colormap, InterpolatesBetweenControlPoints) {
  // Halfway between black (t=0) and indigo (.1, 0, .5) at t=.15.
  RGB c = thermal_colormap(0.075f);
  EXPECT_NEAR(c.r, 0.05f, 1e-6f);
  EXPECT_NEAR(c.g, 0.0f, 1e-6f);
  EXPECT_NEAR(c.b, 0.25f, 1e-6f);
}

TEST(Colormap, RangeClampsOutliersAtKSigma) {
  // Nine zeros and one 100: mean 10, population sigma sqrt(1000 - 100) = 30.
  std::vector<float> v(10, 0.0f);
  v[9] = 100;
  HeatmapRange r1 = heatmap_range(v, HeatmapScale::clamp_at_sigma(1));
  EXPECT_FLOAT_EQ(r1.min, 0);
  EXPECT_FLOAT_EQ(r1.max, 40);
  HeatmapRange r3 = heatmap_range(v, HeatmapScale::clamp_at_sigma(3));  // 10 + 90 = 100
  EXPECT_FLOAT_EQ(r3.max, 100);
  HeatmapRange fixed = heatmap_range(v, HeatmapScale::fixed(-1, 2));
  EXPECT_EQ(fixed.min, -1);
  EXPECT_EQ(fixed.max, 2);
  v.push_back(kInfinity);  // ignored by the statistics
  EXPECT_FLOAT_EQ(heatmap_range(v, HeatmapScale::clamp_at_sigma(1)).max, 40);
  EXPECT_THROW(heatmap_range(v, HeatmapScale::clamp_at_sigma(-1)), std::invalid_argument);
}

TEST(Colormap, HeatmapPixelsAndColourBar) {
  // 4x64 map: row 0 holds 0, 1, 2, 4 on a fixed [0, 2] scale; the rest is 1.
  const int w = 4, h = 64;
  std::vector<float> v(w * h, 1.0f);
  v[0] = 0;
  v[2] = 2;
  v[3] = 4;
  Image im = heatmap(v, w, h, HeatmapScale::fixed(0, 2));
  // gap max(2, 1) = 2, bar max(4, 4) = 4, ticks 2.
  ASSERT_EQ(im.width(), 4 + 2 + 4 + 2);
  ASSERT_EQ(im.height(), h);
  auto display = [&](int x, int y) {
    RGB c = im.rgb_at(x, y);
    return RGB(srgb_encode(c.r), srgb_encode(c.g), srgb_encode(c.b));
  };
  auto near = [](RGB a, RGB b) {
    return std::abs(a.r - b.r) < 1e-5f && std::abs(a.g - b.g) < 1e-5f &&
           std::abs(a.b - b.b) < 1e-5f;
  };
  EXPECT_TRUE(near(display(0, 0), RGB(0)));
  EXPECT_TRUE(near(display(1, 0), thermal_colormap(0.5f)));
  EXPECT_TRUE(near(display(2, 0), RGB(1)));
  EXPECT_TRUE(near(display(3, 0), RGB(1)));  // clamped
  EXPECT_TRUE(near(display(4, 5), RGB(0.5f)));  // gap
  EXPECT_TRUE(near(display(6, 0), RGB(1)));   // bar top = max
  EXPECT_TRUE(near(display(6, h - 1), RGB(0)));  // bar bottom = min
  EXPECT_TRUE(near(display(11, 0), RGB(1)));     // tick at the max
  EXPECT_TRUE(near(display(11, 16), RGB(1)));    // tick at 3/4: round(.25 * 63) = 16
  EXPECT_TRUE(near(display(11, 17), RGB(0.5f)));
  EXPECT_THROW(heatmap(v, 5, h, HeatmapScale{}), std::invalid_argument);
}

// A ramp 0 .. 1 along x split into 4 bands: lines where the band changes, between columns
// (the left pixel of each pair is drawn), and none where values are missing.
TEST(Colormap, ContoursFollowBandChanges) {
  const int w = 8, h = 2;
  std::vector<float> v(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) v[y * w + x] = x / 7.0f;
  v[1 * w + 5] = std::nanf("");
  Image picture = heatmap(v, w, h, HeatmapScale::fixed(0, 1));
  draw_contours(picture, v, w, h, {0, 1}, 4);
  // Bands floor(4 x / 7): 0 0 1 1 2 2 3 3.
  for (int x = 0; x < w; ++x) {
    bool line = x == 1 || x == 3 || x == 5;
    EXPECT_EQ(picture.rgb_at(x, 0).r == 0 && picture.rgb_at(x, 0).g == 0, line || x == 0) << x;
  }
  // Row 1: beside the NaN at x = 5 no line is drawn (row 0's x = 5 has one).
  EXPECT_NE(picture.rgb_at(4, 1).g, 0);
}

}  // namespace
}  // namespace entropic
