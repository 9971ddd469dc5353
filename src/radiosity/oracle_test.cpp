// What every oracle shares: registration (names, parameters, defaults), parameter validation,
// and a zero kernel for all-zero samples.
#include "radiosity/oracle.h"

#include <gtest/gtest.h>

#include "radiosity/oracle_test_util.h"

namespace entropic {
namespace {

class EveryOracle : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryOracle, IsRegisteredWithLines) {
  const PluginInfo* info = oracle_registry().info(GetParam());
  ASSERT_NE(info, nullptr);
  EXPECT_NE(declared_param(info, "lines"), nullptr);
  EXPECT_EQ(test::make_oracle(GetParam(), {int_param("lines", 7)})->lines(), 7);
  EXPECT_EQ(test::creation_error(GetParam(), {int_param("lines", 0, 4)}),
            "s.pbrt:4:5: error: 'lines' must be at least 1");
}

// Every F_k = 0 (no pair sees the other): nothing to refine.
TEST_P(EveryOracle, AllZeroSamplesGiveAZeroKernel) {
  auto oracle = test::make_oracle(GetParam());
  std::vector<float> F(10, 0.0f), point_factors(10, 0.0f);
  EXPECT_EQ(test::kernel(*oracle, F, {}, point_factors), 0);
  EXPECT_EQ(test::kernel(*oracle, {0.0f}, {}, {0.0f}), 0);
}

INSTANTIATE_TEST_SUITE_P(Oracles, EveryOracle, ::testing::ValuesIn(test::kOracleNames),
                         [](const auto& info) { return std::string(info.param); });

TEST(OracleParams, UnknownParameterListsTheValidOnes) {
  EXPECT_EQ(test::creation_error("ks", {float_param("alpha", 0.5f, 2)}),
            "s.pbrt:2:5: error: unknown parameter 'alpha' for oracle 'ks'; valid parameters: "
            "\"integer lines\"");
  EXPECT_EQ(test::creation_error("mi", {int_param("points", 3, 2)}),
            "s.pbrt:2:5: error: unknown parameter 'points' for oracle 'mi'; valid parameters: "
            "\"integer lines\", \"float alpha\"");
}

TEST(OracleParams, AlphaMustBePositiveAndFinite) {
  for (const char* name : {"ti", "is", "mi"}) {
    EXPECT_EQ(test::creation_error(name, {float_param("alpha", 0, 3)}),
              "s.pbrt:3:5: error: 'alpha' must be positive and finite, got 0")
        << name;
    EXPECT_EQ(test::creation_error(name, {float_param("alpha", -0.5f, 3)}),
              "s.pbrt:3:5: error: 'alpha' must be positive and finite, got -0.5")
        << name;
    EXPECT_EQ(test::creation_error(name, {float_param("alpha", kInfinity, 3)}),
              "s.pbrt:3:5: error: 'alpha' must be positive and finite, got inf")
        << name;
    EXPECT_EQ(test::creation_error(name, {float_param("alpha", 0.25f, 3)}), "") << name;
  }
}

TEST(OracleParams, PointsMustBePositive) {
  EXPECT_EQ(test::creation_error("rs", {int_param("points", 0, 5)}),
            "s.pbrt:5:5: error: 'points' must be at least 1");
}

}  // namespace
}  // namespace entropic
