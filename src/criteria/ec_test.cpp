// "ec": the entropy-based contrast of thesis chapter 4, eqs. 4.11-4.18, 4.22, 4.23.
#include <gtest/gtest.h>

#include <vector>

#include "criteria/criterion_test_util.h"

namespace entropic {
namespace {

using namespace testing;

// Grey {1, 1, 2}: every channel has C^c = 1 - 1.5 / log2 3 = 0.053605 and mean 4/3, and the
// binary contrast 1 - H_b(1/3) = 0.081704.
const std::vector<CriterionSample> kGrey = grey({1, 1, 2});

TEST(EntropyContrast, ImportanceWeightedColourContrastEq422) {
  auto ec = make_criterion("ec");  // delta = 1, entropy, perceptual weights
  // sum_c w_c C^c q^c with q_1 = 4/3 and sum w = 1: 0.053605 * 4/3 = 0.0714738.
  EXPECT_NEAR(evaluate(*ec, kGrey), 0.0714738, 1e-6);
  // A level-2 node, q_2 = q_1 / 4: 0.0178685.
  EXPECT_NEAR(evaluate(*ec, kGrey, 2), 0.0178685, 1e-6);
  // Mitchell's weights sum to 1.3: 0.0714738 * 1.3.
  EXPECT_NEAR(evaluate(*make_criterion("ec", {string_param("weights", "mitchell")}), kGrey),
              0.0929160, 1e-6);
  // Binary colour contrast (eq. 4.12): 0.081704 * 4/3 = 0.108939.
  EXPECT_NEAR(evaluate(*make_criterion("ec", {string_param("colour", "binary")}), kGrey), 0.108939,
              1e-6);
}

TEST(EntropyContrast, NormalisedColourContrastEq413) {
  auto ec = make_criterion("ec", {bool_param("normalize", true)});
  // Equal channel contrasts average to themselves, at every level.
  EXPECT_NEAR(evaluate(*ec, kGrey), 0.0536054, 1e-6);
  EXPECT_NEAR(evaluate(*ec, kGrey, 4), 0.0536054, 1e-6);
}

TEST(EntropyContrast, BlackThroughBrightAndBrightWithABlackSample) {
  auto ec = make_criterion("ec");
  auto binary = make_criterion("ec", {string_param("colour", "binary")});
  // {0 x 7, 10}: H = 0, C^c = 1 in every channel, q = 1.25: 1.25 for both contrasts.
  std::vector<float> black(7, 0.0f);
  black.push_back(10);
  EXPECT_NEAR(evaluate(*ec, grey(black)), 1.25, 1e-6);
  EXPECT_NEAR(evaluate(*binary, grey(black)), 1.25, 1e-6);
  // {10 x 7, 0}: C^c = 1 - log2 7 / 3 = 0.064215, but p_min = 0 makes C_b = 1; q = 8.75.
  std::vector<float> bright(7, 10.0f);
  bright.push_back(0);
  EXPECT_NEAR(evaluate(*ec, grey(bright)), 0.561881, 1e-5);
  EXPECT_NEAR(evaluate(*binary, grey(bright)), 8.75, 1e-5);
}

TEST(EntropyContrast, GeometryMixEq423) {
  // Flat colour, geometry factors {1, 1, 2} (or {1, 1, 4}), delta = 0.9: 0.1 * C_g.
  std::vector<CriterionSample> g{hit(RGB(1), 1), hit(RGB(1), 1), hit(RGB(1), 2)};
  auto mix = [&](std::vector<Parameter> p, const std::vector<CriterionSample>& s) {
    p.push_back(float_param("delta", 0.9f));
    return evaluate(*make_criterion("ec", std::move(p)), s);
  };
  EXPECT_NEAR(mix({}, g), 0.1 * 0.0536054, 1e-7);                                    // eq. 4.15
  EXPECT_NEAR(mix({string_param("geometry", "binary")}, g), 0.1 * 0.0817042, 1e-7);  // eq. 4.16
  g[2].geometry = 4;  // eq. 4.17: log2 4 = 2, clamped to 1 by default
  EXPECT_NEAR(mix({string_param("geometry", "logdiff")}, g), 0.1, 1e-7);
  EXPECT_NEAR(mix({string_param("geometry", "logdiff"), float_param("logclamp", 3)}, g), 0.2, 1e-7);
  // A ray that misses has g = 0: binary geometry contrast 1.
  g[2] = CriterionSample{RGB(1), 0, kInfinity};
  EXPECT_NEAR(mix({string_param("geometry", "binary")}, g), 0.1, 1e-7);
}

TEST(EntropyContrast, ParameterErrors) {
  EXPECT_EQ(creation_error("ec", {string_param("geometry", "binary", 2)}),
            "s.pbrt:2:5: error: parameter 'geometry' is not used by criterion 'ec' with these "
            "settings");
  EXPECT_EQ(creation_error("ec", {float_param("delta", 0.9f), float_param("logclamp", 2, 3)}),
            "s.pbrt:3:5: error: parameter 'logclamp' is not used by criterion 'ec' with these "
            "settings");
  EXPECT_EQ(creation_error("ec", {float_param("delta", 0.5f), string_param("geometry", "logdiff"),
                                  float_param("logclamp", 0, 4)}),
            "s.pbrt:4:5: error: logclamp must be positive and finite, got 0");
  EXPECT_EQ(creation_error("ec", {string_param("colour", "shannon", 5)}),
            "s.pbrt:5:5: error: unknown colour 'shannon'; valid values: entropy, binary");
  EXPECT_EQ(
      creation_error("ec", {float_param("delta", 0.5f), string_param("geometry", "depth", 6)}),
      "s.pbrt:6:5: error: unknown geometry 'depth'; valid values: entropy, binary, logdiff");
  EXPECT_EQ(creation_error("ec", {float_param("delta", 2, 7)}),
            "s.pbrt:7:5: error: delta must be in [0, 1], got 2");
}

}  // namespace
}  // namespace entropic
