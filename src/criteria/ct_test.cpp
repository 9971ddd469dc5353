// "ct": the confidence test of eq. 2.11 with Student-t quantiles from Boost.Math, checked
// against the quantile table of the thesis digest.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "criteria/criterion_test_util.h"

namespace entropic {
namespace {

using namespace testing;

// n grey samples, half 0 and half 1: s^2 = n (1/4) / (n - 1), and s / sqrt(n) = 1/(2 sqrt(n-1)).
std::vector<CriterionSample> halves(int n) {
  std::vector<float> v;
  for (int i = 0; i < n; ++i) v.push_back(float(i % 2));
  return grey(v);
}
double standard_error(int n) { return 0.5 / std::sqrt(n - 1.0); }

TEST(ConfidenceTest, QuantilesOfTheDigest) {
  // t quantiles (0.90 / 0.95): dof 7 1.415 / 1.895, dof 15 1.341 / 1.753, dof 59 1.296 / 1.671.
  // The value divided by s / sqrt(n) is the quantile; the defaults are alpha = 0.1, one-sided.
  auto one = make_criterion("ct");
  auto two = make_criterion("ct", {string_param("quantile", "two-sided")});
  struct Row {
    int dof;
    double q90, q95;
  };
  for (Row r : {Row{7, 1.415, 1.895}, Row{15, 1.341, 1.753}, Row{59, 1.296, 1.671}}) {
    int n = r.dof + 1;
    EXPECT_NEAR(evaluate(*one, halves(n)) / standard_error(n), r.q90, 5e-4) << r.dof;
    EXPECT_NEAR(evaluate(*two, halves(n)) / standard_error(n), r.q95, 5e-4) << r.dof;
  }
  // alpha = 0.05 one-sided is the 0.95 quantile too.
  auto a05 = make_criterion("ct", {float_param("alpha", 0.05f)});
  EXPECT_NEAR(evaluate(*a05, halves(8)) / standard_error(8), 1.895, 5e-4);
  // Beyond the tabulated counts: t_{0.90, 299} is 1.2844, close to the normal 1.2816.
  EXPECT_NEAR(evaluate(*one, halves(300)) / standard_error(300), 1.2844, 5e-4);
}

TEST(ConfidenceTest, StopsWithinTheTolerance) {
  auto ct = make_criterion("ct");  // tolerance 0.025
  // 8 samples, half 0 and half 1: 1.414924 * 0.188982 = 0.267395 > 0.025: refine.
  NodeSummary s = NodeSummary::of(halves(8), ct->quantities());
  EXPECT_NEAR(ct->evaluate(s, node_info(s, 1)), 0.267395488, 1e-6);
  EXPECT_TRUE(ct->refine(s, node_info(s, 1)));
  // Values 0.5 +- 0.01: s / sqrt(8) = 0.0037796, times 1.414924 = 0.0053479 < 0.025: stop.
  NodeSummary close = NodeSummary::of(
      grey({0.49f, 0.51f, 0.49f, 0.51f, 0.49f, 0.51f, 0.49f, 0.51f}), ct->quantities());
  EXPECT_NEAR(ct->evaluate(close, node_info(close, 1)), 0.0053479, 1e-6);
  EXPECT_FALSE(ct->refine(close, node_info(close, 1)));
  // s = 0: stop.
  EXPECT_EQ(evaluate(*ct, grey({0.7f, 0.7f, 0.7f})), 0);
}

TEST(ConfidenceTest, LuminanceOrEveryChannel) {
  // A blue-only edge: Y = 0.0722 * {0, 1}, while the blue channel itself is {0, 1}.
  std::vector<CriterionSample> blue;
  for (int i = 0; i < 8; ++i) blue.push_back(testing::hit(RGB(0, 0, float(i % 2))));
  double luminance = evaluate(*make_criterion("ct"), blue);
  double rgb = evaluate(*make_criterion("ct", {string_param("channels", "rgb")}), blue);
  EXPECT_NEAR(luminance, 0.0722 * 0.267395488, 1e-6);
  EXPECT_NEAR(rgb, 0.267395488, 1e-6);
}

TEST(ConfidenceTest, ParameterErrors) {
  EXPECT_EQ(creation_error("ct", {float_param("alpha", 1.5f, 3)}),
            "s.pbrt:3:5: error: alpha must be in (0, 1), got 1.5");
  EXPECT_EQ(creation_error("ct", {float_param("alpha", 0, 3)}),
            "s.pbrt:3:5: error: alpha must be in (0, 1), got 0");
  EXPECT_EQ(creation_error("ct", {float_param("alpha", 1, 3)}),
            "s.pbrt:3:5: error: alpha must be in (0, 1), got 1");
  EXPECT_EQ(creation_error("ct", {string_param("quantile", "both", 6)}),
            "s.pbrt:6:5: error: unknown quantile 'both'; valid values: one-sided, two-sided");
}

}  // namespace
}  // namespace entropic
