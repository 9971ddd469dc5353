// "kl", "cs", "hl" (eq. 6.15) and their square roots (Def. 80) on the luminance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "criteria/criterion_test_util.h"

namespace entropic {
namespace {

using namespace testing;

TEST(DivergenceCriteria, BlackThroughBright) {
  // {0 x 7, 10}: mean(Y) = 1.25, n = 8; D_KL = log2 8 = 3, D_chi2 = 7, D_h2 = 1 - 1/sqrt 8.
  std::vector<float> v(7, 0.0f);
  v.push_back(10);
  std::vector<CriterionSample> s = grey(v);
  EXPECT_NEAR(evaluate(*make_criterion("kl"), s), 1.25 * 3 / 8, 1e-6);                  // 0.46875
  EXPECT_NEAR(evaluate(*make_criterion("kl-sqrt"), s), 1.25 * std::sqrt(3) / 8, 1e-6);  // 0.270633
  EXPECT_NEAR(evaluate(*make_criterion("cs"), s), 1.25 * 7 / 8, 1e-6);                  // 1.09375
  EXPECT_NEAR(evaluate(*make_criterion("cs-sqrt"), s), 0.413399, 1e-6);  // 1.25 sqrt 7 / 8
  EXPECT_NEAR(evaluate(*make_criterion("hl"), s), 0.101007, 1e-6);       // 1.25 * 0.646447 / 8
  EXPECT_NEAR(evaluate(*make_criterion("hl-sqrt"), s), 0.125628, 1e-6);  // 1.25 sqrt(..) / 8
}

TEST(DivergenceCriteria, TheOneOverNFactorEndsBatches) {
  // {0, 1} and {0, 0, 1, 1} both have D_KL = 1 bit and mean 0.5: 0.25, then 0.125.
  auto kl = make_criterion("kl");
  EXPECT_NEAR(evaluate(*kl, grey({0, 1})), 0.25, 1e-7);
  EXPECT_NEAR(evaluate(*kl, grey({0, 0, 1, 1})), 0.125, 1e-7);
}

TEST(DivergenceCriteria, UseTheLuminance) {
  // Pure red and pure green: Y = (0.2126, 0.7152), p = (0.229144, 0.770856), H = 0.776516,
  // D_KL = 1 - H = 0.223484; mean(Y) = 0.4639: 0.4639 * 0.223484 / 2 = 0.051837.
  EXPECT_NEAR(evaluate(*make_criterion("kl"), {hit(RGB(1, 0, 0)), hit(RGB(0, 1, 0))}), 0.051837,
              1e-6);
}

TEST(DivergenceCriteria, ThesisNamesAreAliases) {
  std::vector<CriterionSample> s = grey({0.1f, 0.5f, 0.2f, 0.9f});
  for (std::string name : {"kl", "cs", "hl"}) {
    std::string upper = name;
    for (char& ch : upper) ch = char(std::toupper(ch));
    EXPECT_EQ(evaluate(*make_criterion(upper), s), evaluate(*make_criterion(name), s));
    EXPECT_EQ(evaluate(*make_criterion(upper + "1/2"), s),
              evaluate(*make_criterion(name + "-sqrt"), s));
    EXPECT_NE(evaluate(*make_criterion(name), s), evaluate(*make_criterion(name + "-sqrt"), s));
  }
}

}  // namespace
}  // namespace entropic
