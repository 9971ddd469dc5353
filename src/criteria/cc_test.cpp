// "cc" and "ic": Mitchell's per-channel contrast test with mean or importance weights, and
// the luminance variant of chapter 6.
#include <gtest/gtest.h>

#include <vector>

#include "criteria/criterion_test_util.h"

namespace entropic {
namespace {

using namespace testing;

// R {1, 3} (C = 0.5, mean 2), G flat, B {0.01, 0.03} (C = 0.5, mean 0.02).
const std::vector<CriterionSample> kSamples{hit(RGB(1, 1, 0.01f)), hit(RGB(3, 1, 0.03f))};

TEST(ClassicContrast, RGBRefinesIfAnyChannelReachesItsThreshold) {
  auto cc = make_criterion("cc");
  // Weighted contrasts (1, 0, 0.01) over the thresholds (0.4, 0.3, 0.6): max = 2.5.
  EXPECT_NEAR(evaluate(*cc, kSamples), 2.5, 1e-6);
  NodeSummary s = NodeSummary::of(kSamples, cc->quantities());
  EXPECT_TRUE(cc->refine(s, node_info(s, 1), 2.5f));   // red: 1 >= 2.5 * 0.4
  EXPECT_FALSE(cc->refine(s, node_info(s, 1), 2.6f));  // red: 1 < 1.04, the others pass too
  // Only the blue channel has contrast: 0.01 / 0.6.
  std::vector<CriterionSample> blue{hit(RGB(1, 1, 0.01f)), hit(RGB(1, 1, 0.03f))};
  EXPECT_NEAR(evaluate(*cc, blue), 0.01 / 0.6, 1e-6);
  // The mean weighting is per pixel, so it does not change with the level.
  EXPECT_NEAR(evaluate(*cc, kSamples, 3), 2.5, 1e-6);
}

TEST(ClassicContrast, LuminanceIsGlassnerWeighted) {
  auto cc = make_criterion("cc", {string_param("channels", "luminance")});
  // Grey samples have Y = the grey value: C(Y) mean(Y) = 0.5 * 2 = 1 and 0.5 * 0.02 = 0.01.
  EXPECT_NEAR(evaluate(*cc, grey({1, 3})), 1, 1e-6);
  EXPECT_NEAR(evaluate(*cc, grey({0.01f, 0.03f})), 0.01, 1e-8);
  // A pure red edge: Y = 0.2126 {1, 3}, C(Y) = 0.5, mean 0.4252.
  EXPECT_NEAR(evaluate(*cc, {hit(RGB(1, 0, 0)), hit(RGB(3, 0, 0))}), 0.2126, 1e-6);
}

TEST(ImportanceContrast, WeightsByTheNodeImportance) {
  auto ic = make_criterion("ic");
  // For a pixel q_1 is the channel mean: the same as "cc".
  EXPECT_NEAR(evaluate(*ic, kSamples), 2.5, 1e-6);
  // At level 3, q_3 = mean / 16 (eq. 4.21): 2.5 / 16.
  EXPECT_NEAR(evaluate(*ic, kSamples, 3), 2.5 / 16, 1e-6);
  // The importance the scheme passes is used as given (e.g. the exact product of eq. 4.20).
  NodeSummary s = NodeSummary::of(kSamples, ic->quantities());
  EXPECT_NEAR(ic->evaluate(s, NodeInfo{RGB(0.8f, 0, 0)}), 0.5 * 0.8 / 0.4, 1e-6);
}

}  // namespace
}  // namespace entropic
