#include "image/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace entropic {
namespace {

// A pixel whose 8-bit display values are exactly (r, g, b).
RGB from_8bit(int r, int g, int b) {
  return {srgb_decode(r / 255.0f), srgb_decode(g / 255.0f), srgb_decode(b / 255.0f)};
}

Image two_pixels(RGB a, RGB b) {
  Image im = Image::rgb(2, 1);
  im.set_rgb(0, 0, a);
  im.set_rgb(1, 0, b);
  return im;
}

TEST(Metrics, HandComputedEightBitErrors) {
  Image ref = two_pixels(from_8bit(10, 20, 30), from_8bit(100, 150, 200));
  Image test = two_pixels(from_8bit(13, 20, 26), from_8bit(100, 155, 190));
  // Differences: pixel 0 (3, 0, -4), pixel 1 (0, 5, -10).
  // MSE_R = (9 + 0) / 2 = 4.5, MSE_G = (0 + 25) / 2 = 12.5, MSE_B = (16 + 100) / 2 = 58.
  // RMSEa = sqrt((4.5 + 12.5 + 58) / 3) = sqrt(25) = 5; PSNRa = 20 log10(51) = 34.1514035...
  // RMSEp^2 = .2126 * 4.5 + .7152 * 12.5 + .0722 * 58 = .9567 + 8.94 + 4.1876 = 14.0843.
  ImageMetrics m = compare_images(ref, test);
  EXPECT_NEAR(m.mse[0], 4.5, 1e-12);
  EXPECT_NEAR(m.mse[1], 12.5, 1e-12);
  EXPECT_NEAR(m.mse[2], 58, 1e-12);
  EXPECT_NEAR(m.rmse_a, 5, 1e-9);
  EXPECT_NEAR(m.rmse_p, 3.7529055410441656, 1e-9);
  EXPECT_NEAR(m.psnr_a, 34.15140352195873, 1e-9);
  EXPECT_NEAR(m.psnr_p, 36.64345093762793, 1e-9);
}

TEST(Metrics, LinearAndRelativeMse) {
  Image ref = Image::rgb(1, 1), test = Image::rgb(1, 1);
  ref.set_rgb(0, 0, RGB(0.5f, 0.25f, 1));
  test.set_rgb(0, 0, RGB(0.75f, 0.25f, 0.5f));
  // Squared differences .0625, 0, .25: linear MSE = .3125 / 3.
  // Relative: (.0625 / (.25 + .01) + 0 + .25 / (1 + .01)) / 3 = 0.162636455953...
  ImageMetrics m = compare_images(ref, test);
  EXPECT_NEAR(m.mse_linear, 0.10416666666666667, 1e-12);
  EXPECT_NEAR(m.mse_relative, 0.16263645595328763, 1e-12);
  // Luminance .2126 * .5 + .7152 * .25 + .0722 = .3573 against .2126 * .75 + .7152 * .25 +
  // .0722 * .5 = .37435: the test is 4.77% brighter.
  EXPECT_NEAR(m.mean_bias, 0.37435 / 0.3573 - 1, 1e-6);
}

TEST(Metrics, IdenticalImagesHaveInfinitePsnr) {
  Image a = two_pixels(RGB(0.2f), RGB(3, 0.5f, 0));
  ImageMetrics m = compare_images(a, a);
  EXPECT_EQ(m.rmse_a, 0);
  EXPECT_TRUE(std::isinf(m.psnr_a) && m.psnr_a > 0);
  EXPECT_TRUE(std::isinf(m.psnr_p) && m.psnr_p > 0);
  EXPECT_NE(format_metrics(m).find("PSNRp         inf dB"), std::string::npos) << format_metrics(m);
  EXPECT_NE(format_metrics_json(m).find("\"psnr_p\": null"), std::string::npos);
}

TEST(Metrics, ValuesAboveWhiteCompareAsWhite) {
  // The display scale clamps: 2.0 and 5.0 are both 255, so only linear metrics differ.
  Image a = two_pixels(RGB(2), RGB(0)), b = two_pixels(RGB(5), RGB(0));
  ImageMetrics m = compare_images(a, b);
  EXPECT_EQ(m.rmse_a, 0);
  EXPECT_NEAR(m.mse_linear, 9.0 / 2, 1e-12);  // (3^2 * 3 channels) / (2 pixels * 3 channels)
}

TEST(Metrics, SizeMismatchIsAnError) {
  try {
    compare_images(Image::rgb(2, 1), Image::rgb(1, 2));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "image sizes differ: reference is 2x1, test is 1x2");
  }
}

TEST(Metrics, ErrorMaps) {
  Image ref = two_pixels(from_8bit(10, 20, 30), from_8bit(100, 150, 200));
  Image test = two_pixels(from_8bit(13, 20, 26), from_8bit(100, 155, 190));
  std::vector<float> e = error_map(ref, test, ErrorMapKind::Display8Bit);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NEAR(e[0], std::sqrt((9.0 + 0 + 16) / 3), 1e-6);
  EXPECT_NEAR(e[1], std::sqrt((0 + 25.0 + 100) / 3), 1e-6);

  Image a = Image::rgb(1, 1), b = Image::rgb(1, 1);
  a.set_rgb(0, 0, RGB(0.5f, 0.25f, 1));
  b.set_rgb(0, 0, RGB(0.75f, 0.25f, 0.5f));
  EXPECT_NEAR(error_map(a, b, ErrorMapKind::LinearRelative)[0], 0.16263645595328763, 1e-7);
}

TEST(Metrics, FormatsFixedText) {
  Image ref = two_pixels(from_8bit(10, 20, 30), from_8bit(100, 150, 200));
  Image test = two_pixels(from_8bit(13, 20, 26), from_8bit(100, 155, 190));
  std::string text = format_metrics(compare_images(ref, test));
  EXPECT_EQ(text.substr(0, text.find("MSE linear")),
            "RMSEa         5.000000\n"
            "RMSEp         3.752906\n"
            "PSNRa         34.1514 dB\n"
            "PSNRp         36.6435 dB\n"
            "MSE R G B     4.500000 12.500000 58.000000  (8-bit)\n");
}

}  // namespace
}  // namespace entropic
