// The HCT term h_alpha(p) = (p - p^alpha) / (alpha - 1) (Def. 71) against hand values.
#include "radiosity/hct_entropy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace entropic {
namespace {

TEST(HctTerm, HandValues) {
  // alpha = 0.5: (0.25 - sqrt 0.25) / -0.5 = (0.25 - 0.5) / -0.5 = 0.5, its peak
  // p* = alpha^(1/(1-alpha)) = 0.25.
  EXPECT_NEAR(HctTerm(0.5)(0.25), 0.5, 1e-15);
  // alpha = 1.5: (0.25 - 0.25^1.5) / 0.5 = (0.25 - 0.125) / 0.5 = 0.25.
  EXPECT_NEAR(HctTerm(1.5)(0.25), 0.25, 1e-15);
  // alpha = 1: -p ln p; at p = 1/e it is 1/e; at 0.25 it is 0.25 ln 4 = 0.34657359.
  EXPECT_NEAR(HctTerm(1)(std::exp(-1.0)), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(HctTerm(1)(0.25), 0.25 * std::log(4.0), 1e-15);
  // alpha = 2: p - p^2 = 0.1875 at 0.25.
  EXPECT_NEAR(HctTerm(2)(0.25), 0.1875, 1e-15);
}

TEST(HctTerm, ZeroAtTheEndsAndNegativeAboveOne) {
  for (double alpha : {0.5, 1.0, 1.5}) {
    EXPECT_EQ(HctTerm(alpha)(0), 0) << alpha;
    EXPECT_NEAR(HctTerm(alpha)(1), 0, 1e-15) << alpha;
  }
  // alpha = 1: -2 ln 2; alpha = 0.5: (2 - sqrt 2) / -0.5 = -1.17157288.
  EXPECT_NEAR(HctTerm(1)(2), -2 * std::log(2.0), 1e-15);
  EXPECT_NEAR(HctTerm(0.5)(2), -2 * (2 - std::sqrt(2.0)), 1e-14);
}

TEST(HctTerm, ShannonLimit) {
  double shannon = HctTerm(1)(0.3);
  // Within 1e-6 of 1 the limit itself is used ...
  EXPECT_EQ(HctTerm(1 + 1e-7)(0.3), shannon);
  EXPECT_EQ(HctTerm(1 - 1e-7)(0.3), shannon);
  EXPECT_TRUE(is_shannon_limit(1 - 9e-7));
  EXPECT_FALSE(is_shannon_limit(1 + 2e-6));
  // ... and just outside it the general form meets it: d h_alpha / d alpha at alpha = 1 is
  // -p ln^2 p / 2 = -0.217, so a step of 2e-6 moves h by about 4.3e-7.
  EXPECT_NEAR(HctTerm(1 + 2e-6)(0.3), shannon, 1e-6);
  EXPECT_NEAR(HctTerm(1 - 2e-6)(0.3), shannon, 1e-6);
}

TEST(HctTerm, QuarterPowersMatchTheDefinition) {
  // The square-root form of quarter-integer alphas against (p - p^alpha) / (alpha - 1) in
  // long double, over form factors from 1e-9 to 2 (the oracles' range, beyond 1 included).
  for (double alpha : {0.25, 0.5, 0.75, 1.25, 1.5, 1.75, 2.0, 3.0, 4.0}) {
    HctTerm h(alpha);
    for (double p = 1e-9; p <= 2; p *= 1.37) {
      long double exact = (p - std::pow((long double)p, (long double)alpha)) / (alpha - 1);
      EXPECT_NEAR(h(p), double(exact), 1e-15 + 1e-14 * std::abs(double(exact)))
          << alpha << " " << p;
    }
  }
  // A hair off a quarter the general form takes over, continuously.
  EXPECT_NEAR(HctTerm(0.5 + 1e-9)(0.3), HctTerm(0.5)(0.3), 1e-8);
  EXPECT_NEAR(HctTerm(1.25 - 1e-9)(0.3), HctTerm(1.25)(0.3), 1e-8);
}

}  // namespace
}  // namespace entropic
