#include "regress/bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace entropic {
namespace {

ImageMetrics metrics(double psnr_p, double rmse_p, double mse_relative, double mean_bias) {
  ImageMetrics m;
  m.psnr_p = psnr_p;
  m.rmse_p = rmse_p;
  m.mse_relative = mse_relative;
  m.mean_bias = mean_bias;
  return m;
}

// The single check of a bounds object with one bound set.
BoundCheck only_check(const Bounds& b, const ImageMetrics& m) {
  std::vector<BoundCheck> checks = check_bounds(b, m);
  EXPECT_EQ(checks.size(), 1u);
  return checks.at(0);
}

TEST(Bounds, PsnrAtLeast) {
  Bounds b;
  b.psnr_p_min = 30;
  EXPECT_TRUE(only_check(b, metrics(30.001, 0, 0, 0)).passed);
  EXPECT_TRUE(only_check(b, metrics(30, 0, 0, 0)).passed);  // on the bound passes
  EXPECT_FALSE(only_check(b, metrics(29.999, 0, 0, 0)).passed);
  EXPECT_TRUE(only_check(b, metrics(std::numeric_limits<double>::infinity(), 0, 0, 0)).passed);
  const BoundCheck c = only_check(b, metrics(29.999, 0, 0, 0));
  EXPECT_EQ(c.metric, "PSNRp");
  EXPECT_EQ(c.key, "psnr_p_min");
  EXPECT_TRUE(c.at_least);
  EXPECT_EQ(c.limit, 30);
  EXPECT_EQ(c.value, 29.999);
  // The failing relation, with the decimals that tell the value from the bound.
  EXPECT_EQ(format_check(c), "PSNRp 29.999 < 30.000");
}

TEST(Bounds, RmseAtMost) {
  Bounds b;
  b.rmse_p_max = 5;
  EXPECT_TRUE(only_check(b, metrics(0, 4.999, 0, 0)).passed);
  EXPECT_TRUE(only_check(b, metrics(0, 5, 0, 0)).passed);
  EXPECT_FALSE(only_check(b, metrics(0, 5.001, 0, 0)).passed);
  EXPECT_EQ(format_check(only_check(b, metrics(0, 4.25, 0, 0))), "RMSEp 4.25 <= 5.00");
}

TEST(Bounds, RelativeMseAtMost) {
  Bounds b;
  b.mse_relative_max = 0.01;
  EXPECT_TRUE(only_check(b, metrics(0, 0, 0.00999, 0)).passed);
  EXPECT_FALSE(only_check(b, metrics(0, 0, 0.01001, 0)).passed);
  EXPECT_EQ(format_check(only_check(b, metrics(0, 0, 0.01001, 0))), "relMSE 0.01001 > 0.01");
}

TEST(Bounds, BiasBoundsItsMagnitude) {
  Bounds b;
  b.mean_bias_max = 0.02;
  EXPECT_TRUE(only_check(b, metrics(0, 0, 0, 0.0199)).passed);
  EXPECT_TRUE(only_check(b, metrics(0, 0, 0, -0.0199)).passed);
  EXPECT_FALSE(only_check(b, metrics(0, 0, 0, 0.0201)).passed);
  EXPECT_FALSE(only_check(b, metrics(0, 0, 0, -0.0201)).passed);
  EXPECT_DOUBLE_EQ(only_check(b, metrics(0, 0, 0, -0.0201)).value, 0.0201);
}

TEST(Bounds, NanNeverPasses) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Bounds b;
  b.psnr_p_min = 0;
  b.rmse_p_max = 1e9;
  for (const BoundCheck& c : check_bounds(b, metrics(nan, nan, 0, 0))) EXPECT_FALSE(c.passed);
}

TEST(Bounds, AllBoundsInOrderAndNoneWhenUnset) {
  EXPECT_TRUE(check_bounds(Bounds{}, metrics(1, 2, 3, 4)).empty());
  Bounds b{20.0, 10.0, 1.0, 0.5};
  std::vector<BoundCheck> checks = check_bounds(b, metrics(25, 11, 0.5, 0.1));
  ASSERT_EQ(checks.size(), 4u);
  EXPECT_EQ(checks[0].metric, "PSNRp");
  EXPECT_EQ(checks[1].metric, "RMSEp");
  EXPECT_EQ(checks[2].metric, "relMSE");
  EXPECT_EQ(checks[3].metric, "|bias|");
  EXPECT_TRUE(checks[0].passed);
  EXPECT_FALSE(checks[1].passed);  // 11 > 10
  EXPECT_TRUE(checks[2].passed);
  EXPECT_TRUE(checks[3].passed);
}

}  // namespace
}  // namespace entropic
