// "pv": Simmons-Sequin's priority value, eqs. 2.7, 2.14, 2.15.
#include <gtest/gtest.h>

#include <vector>

#include "criteria/criterion_test_util.h"

namespace entropic {
namespace {

using namespace testing;

// C(R) = C(B) = 0.5 (R {1, 3}, B {0.01, 0.03}), G flat; depths {1, 4}: p_d = 0.75.
const std::vector<CriterionSample> kSamples{hit(RGB(1, 1, 0.01f), 1, 1),
                                            hit(RGB(3, 1, 0.03f), 1, 4)};

TEST(PriorityValue, SimmonsSequinDefaults) {
  // p_c = 0.4 * 0.5 + 0.6 * 0.5 = 0.5; p_v = 0.9 * 0.5 + 0.1 * 0.75 = 0.525.
  EXPECT_NEAR(evaluate(*make_criterion("pv"), kSamples), 0.525, 1e-6);
  EXPECT_NEAR(evaluate(*make_criterion("pv", {float_param("delta", 1)}), kSamples), 0.5, 1e-6);
  EXPECT_NEAR(evaluate(*make_criterion("pv", {float_param("delta", 0)}), kSamples), 0.75, 1e-6);
}

TEST(PriorityValue, Figure413Variant) {
  // Perceptual, mean-weighted: p_c = 0.2126 * 0.5 * 2 + 0.0722 * 0.5 * 0.02 = 0.213322;
  // p_v = 0.9 * 0.213322 + 0.1 * 0.75 = 0.2669898.
  auto pv = make_criterion(
      "pv", {string_param("weights", "perceptual"), bool_param("meanweighted", true)});
  EXPECT_NEAR(evaluate(*pv, kSamples), 0.2669898, 1e-6);
}

TEST(PriorityValue, AMissIsInfinitelyFar) {
  // Flat colour, one hit and one miss: p_d = 1 - D_min / infinity = 1, p_v = 0.1.
  std::vector<CriterionSample> silhouette{hit(RGB(0.5f), 1, 3),
                                          CriterionSample{RGB(0.5f), 0, kInfinity}};
  EXPECT_NEAR(evaluate(*make_criterion("pv"), silhouette), 0.1, 1e-6);
}

TEST(PriorityValue, DeltaOutOfRange) {
  EXPECT_EQ(testing::creation_error("pv", {float_param("delta", 1.5f, 2)}),
            "s.pbrt:2:5: error: delta must be in [0, 1], got 1.5");
  EXPECT_EQ(testing::creation_error("pv", {float_param("delta", -0.1f, 2)}),
            "s.pbrt:2:5: error: delta must be in [0, 1], got -0.1");
}

}  // namespace
}  // namespace entropic
