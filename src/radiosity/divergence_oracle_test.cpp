// The distribution oracles kl, cs, hl (Def. 79) and vt (§6.3.2) against kernels computed by
// hand, and the identities between them and the classic MI oracle (eqs. 6.10-6.13). A_i = 2,
// A_j = 0.5 and A_T = 10, so A_i A_j = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "radiosity/oracle_test_util.h"

namespace entropic {
namespace {

using test::kernel;

// F_k = (0.25, 0.75, 0, 1): F^ = 2, p = (1/8, 3/8, 0, 1/2), N_s = 4.
const std::vector<float> kSamples{0.25f, 0.75f, 0.0f, 1.0f};

TEST(DivergenceOracles, HandValues) {
  for (const char* name : {"kl", "cs", "hl", "vt"})
    EXPECT_EQ(test::make_oracle(name)->lines(), 10) << name;
  // KL: sum p log2(4p) = 1/8 log2 0.5 + 3/8 log2 1.5 + 1/2 log2 2
  //   = -0.125 + 0.375 * 0.5849625 + 0.5 = 0.5943609; kernel 2 * 0.5943609 = 1.1887219.
  EXPECT_NEAR(kernel("kl", kSamples), 2 * (-0.125 + 0.375 * std::log2(1.5) + 0.5), 1e-12);
  EXPECT_NEAR(kernel("kl", kSamples), 1.1887219, 1e-7);
  // CS: 4 (1/64 + 9/64 + 0 + 16/64) - 1 = 0.625; kernel 2 * 0.625 = 1.25.
  EXPECT_NEAR(kernel("cs", kSamples), 1.25, 1e-12);
  // HL: 1/2 sum (sqrt p - 1/2)^2 = 1/2 (0.0214466 + 0.0126276 + 0.25 + 0.0428932) = 0.1634837;
  // kernel 2 * 0.1634837 = 0.3269674.
  double hl = 0.5 * (std::pow(std::sqrt(0.125) - 0.5, 2) + std::pow(std::sqrt(0.375) - 0.5, 2) +
                     0.25 + std::pow(std::sqrt(0.5) - 0.5, 2));
  EXPECT_NEAR(hl, 0.1634837, 1e-7);
  EXPECT_NEAR(kernel("hl", kSamples), 2 * hl, 1e-12);
  // VT: V = (26/64) / 4 - 1/16 = 0.0390625; kernel F^2 V = 4 * 0.0390625 = 0.15625, the biased
  // variance of the F_k: (0.0625 + 0.5625 + 0 + 1) / 4 - 0.5^2 = 0.15625.
  EXPECT_NEAR(kernel("vt", kSamples), 0.15625, 1e-12);
}

TEST(DivergenceOracles, EqualAndSingleSamplesAreUniform) {
  for (const char* name : {"kl", "cs", "hl", "vt"}) {
    EXPECT_NEAR(kernel(name, {0.3f, 0.3f, 0.3f}), 0, 1e-12) << name;
    EXPECT_EQ(kernel(name, {0.3f}), 0) << name;
  }
}

// Samples with varied spread, zeros included.
const std::vector<std::vector<float>> kSampleSets{
    kSamples, {1, 1, 1, 5}, {0.01f, 0.02f, 0.5f, 0, 0, 0.3f, 0.07f}, {3, 2}};

// Eqs. 6.10-6.13: the classic MI kernel (A_i A_j / A_T)[mean(F ln F) - F ln F] equals
// (A_i A_j / (A_T N_s)) F^ D_KL(p, uniform) with D_KL in nats; kl's kernel is A_i A_j F^ D_KL
// in bits, D_bits = D_nats / ln 2. So kl / mi = A_T N_s / ln 2.
TEST(DivergenceOracles, KullbackLeiblerIsTheShannonMutualInformationOracle) {
  for (const auto& F : kSampleSets) {
    double mi = kernel("mi", F);
    ASSERT_GT(mi, 0);
    EXPECT_NEAR(kernel("kl", F) / mi, 10 * double(F.size()) / std::log(2.0), 1e-9);
  }
}

// V = mean(p^2) - 1/N_s^2 = (N_s sum p^2 - 1) / N_s^2 = D_chi2 / N_s^2, so
// vt = A_i A_j F^2 V = (A_i A_j F^ D_chi2) F^ / N_s^2 = cs * F^ / N_s^2.
TEST(DivergenceOracles, VarianceIsChiSquareTimesTheSum) {
  for (const auto& F : kSampleSets) {
    double sum = 0;
    for (float f : F) sum += f;
    double n = F.size();
    EXPECT_NEAR(kernel("vt", F) / (kernel("cs", F) * sum), 1 / (n * n), 1e-9);
  }
}

}  // namespace
}  // namespace entropic
