// The generalised-entropy oracles ti (Def. 71), is (Def. 72) and mi (eq. 2.71, Def. 76)
// against kernels computed by hand from the thesis' formulas, with A_i = 2, A_j = 0.5 and
// A_T = 10 unless a test says otherwise, and h_alpha(p) = (p - p^alpha) / (alpha - 1):
//   h_0.5(p) = 2 (sqrt p - p),   h_1(p) = -p ln p,   h_1.5(p) = 2 (p - p^1.5).
#include <gtest/gtest.h>

#include <cmath>

#include "radiosity/oracle_test_util.h"

namespace entropic {
namespace {

using test::Areas;
using test::kernel;

// F_k = (0.25, 0.75, 0, 1): mean 0.5, so F_ij = A_j mean = 0.25.
const std::vector<float> kSamples{0.25f, 0.75f, 0.0f, 1.0f};

double with_alpha(const std::string& name, double alpha, const std::vector<float>& F,
                  Areas areas = {}) {
  return kernel(name, F, areas, {float_param("alpha", float(alpha))});
}

TEST(TransportedInformation, HandValues) {
  EXPECT_EQ(test::make_oracle("ti")->lines(), 1);
  // A_i h_alpha(0.25):
  //   alpha = 0.5: 2 * 2 (0.5 - 0.25) = 1;   alpha = 1: 2 * 0.25 ln 4 = ln 2;
  //   alpha = 1.5: 2 * 2 (0.25 - 0.125) = 0.5.
  EXPECT_NEAR(with_alpha("ti", 0.5, kSamples), 1.0, 1e-12);
  EXPECT_NEAR(with_alpha("ti", 1, kSamples), std::log(2.0), 1e-12);
  EXPECT_NEAR(with_alpha("ti", 1.5, kSamples), 0.5, 1e-12);
  EXPECT_EQ(kernel("ti", kSamples), with_alpha("ti", 1, kSamples));  // the default
  // One sample F_1 = 0.5: F_ij = 0.25 again.
  EXPECT_NEAR(kernel("ti", {0.5f}), std::log(2.0), 1e-12);
}

TEST(TransportedInformation, EstimateAboveOneIsClampedToOne) {
  // A_j F_1 = 0.5 * 4 = 2 > 1: clamped, h_alpha(1) = 0, accepted for any epsilon > 0 (as the
  // literal h_1(2) = -2 ln 2 < 0 would be).
  for (double alpha : {0.5, 1.0, 1.5}) EXPECT_EQ(with_alpha("ti", alpha, {4.0f}), 0) << alpha;
}

TEST(InformationSmoothness, HandValues) {
  EXPECT_EQ(test::make_oracle("is")->lines(), 10);
  // F_k = (1, 1, 1, 5) with A_j = 0.05: F_ij = 0.05 * 2 = 0.1, F^min_ij = 0.05,
  // F^max_ij = 0.25 [A14]. The kernel is A_i max{|h(0.1) - h(0.05)|, |h(0.25) - h(0.1)|}:
  //   alpha = 0.5: h = 2 (0.316228 - 0.1) = 0.432456, 2 (0.223607 - 0.05) = 0.347214,
  //                2 (0.5 - 0.25) = 0.5; max{0.085242, 0.067544} * 2 = 0.170484;
  //   alpha = 1:   h = 0.1 ln 10 = 0.230259, 0.05 ln 20 = 0.149787, 0.25 ln 4 = 0.346574;
  //                max{0.080472, 0.116315} * 2 = 0.232630;
  //   alpha = 1.5: h = 2 (0.1 - 0.031623) = 0.136754, 2 (0.05 - 0.011180) = 0.077639,
  //                2 (0.25 - 0.125) = 0.25; max{0.059115, 0.113246} * 2 = 0.226491.
  // Either side of the max wins for some alpha.
  const std::vector<float> F{1, 1, 1, 5};
  Areas areas{2, 0.05, 10};
  EXPECT_NEAR(with_alpha("is", 0.5, F, areas), 0.170484, 1e-6);
  EXPECT_NEAR(with_alpha("is", 1, F, areas), 0.232630, 1e-6);
  EXPECT_NEAR(with_alpha("is", 1.5, F, areas), 0.226491, 1e-6);
  // kSamples: F_ij = 0.25, F^min_ij = 0, F^max_ij = 0.5. alpha = 1: h(0.25) = h(0.5) = ln 2 / 2,
  // h(0) = 0: max{ln 2 / 2, 0} * 2 = ln 2.
  EXPECT_NEAR(with_alpha("is", 1, kSamples), std::log(2.0), 1e-12);
  // One sample: F^min = F^max = F, so 0.
  EXPECT_EQ(kernel("is", {0.5f}), 0);
}

TEST(MutualInformation, HandValues) {
  EXPECT_EQ(test::make_oracle("mi")->lines(), 10);
  // alpha = 1 (eq. 2.71): (A_i A_j / A_T) [mean(F ln F) - F ln F] with mean F = 0.5:
  //   mean(F ln F) = (0.25 ln 0.25 + 0.75 ln 0.75 + 0 + 0) / 4 = -0.140584,
  //   F ln F = 0.5 ln 0.5 = -0.346574; (1 / 10) * 0.205990 = 0.0205990.
  double classic =
      0.1 * ((0.25 * std::log(0.25) + 0.75 * std::log(0.75)) / 4 - 0.5 * std::log(0.5));
  EXPECT_NEAR(classic, 0.0205990, 1e-7);
  EXPECT_NEAR(with_alpha("mi", 1, kSamples), classic, 1e-12);
  EXPECT_EQ(kernel("mi", kSamples), with_alpha("mi", 1, kSamples));  // the default
  // alpha != 1: A_i A_j A_T^(alpha-2) (F^alpha - mean(F^alpha)) / (1 - alpha):
  //   alpha = 0.5: 10^-1.5 (sqrt 0.5 - (0.5 + 0.866025 + 0 + 1) / 4) / 0.5
  //              = 0.0316228 * (0.707107 - 0.591506) / 0.5 = 0.00731121;
  //   alpha = 1.5: 10^-0.5 (0.5^1.5 - (0.125 + 0.649519 + 0 + 1) / 4) / -0.5
  //              = 0.316228 * (0.353553 - 0.443630) / -0.5 = 0.0569693 (the magnitude [A15]).
  double half = std::pow(10, -1.5) * (std::sqrt(0.5) - (0.5 + std::sqrt(0.75) + 1) / 4) / 0.5;
  double three_halves =
      std::pow(10, -0.5) * (std::pow(0.5, 1.5) - (0.125 + std::pow(0.75, 1.5) + 1) / 4) / -0.5;
  EXPECT_NEAR(half, 0.00731121, 1e-7);
  EXPECT_NEAR(three_halves, 0.0569693, 1e-6);
  EXPECT_NEAR(with_alpha("mi", 0.5, kSamples), half, 1e-12);
  EXPECT_NEAR(with_alpha("mi", 1.5, kSamples), three_halves, 1e-12);
  // Equal samples (and a single one) have no discretisation error.
  EXPECT_NEAR(with_alpha("mi", 0.5, {0.3f, 0.3f, 0.3f}), 0, 1e-15);
  EXPECT_EQ(kernel("mi", {0.3f}), 0);
}

TEST(GeneralisedEntropyOracles, AlphaNearOneIsTheShannonLimit) {
  for (const char* name : {"ti", "is", "mi"}) {
    // F_ij = 0.1, F^min_ij = 0.05, F^max_ij = 0.25 (as in InformationSmoothness.HandValues).
    const std::vector<float> F{1, 1, 1, 5};
    Areas areas{2, 0.05, 10};
    double shannon = with_alpha(name, 1, F, areas);
    ASSERT_GT(shannon, 0) << name;
    // Within the 1e-6 band: the limit itself.
    EXPECT_DOUBLE_EQ(with_alpha(name, 1 + 1e-7, F, areas), shannon) << name;
    EXPECT_DOUBLE_EQ(with_alpha(name, 1 - 1e-7, F, areas), shannon) << name;
    // Outside it the general forms are continuous: within 1e-4 (relative) at 1e-5 from 1.
    EXPECT_NEAR(with_alpha(name, 1 + 1e-5, F, areas), shannon, 1e-4 * shannon) << name;
    EXPECT_NEAR(with_alpha(name, 1 - 1e-5, F, areas), shannon, 1e-4 * shannon) << name;
  }
}

}  // namespace
}  // namespace entropic
