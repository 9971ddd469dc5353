// "cycles": Blender Cycles' full-against-half-sample convergence test, on hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "criteria/criterion_test_util.h"

namespace entropic {
namespace {

using namespace testing;

TEST(CyclesCriterion, ComparesTheFullAndTheHalfSampleEstimates) {
  auto cycles = make_criterion("cycles");
  EXPECT_FLOAT_EQ(cycles->epsilon(), 0.01f);
  EXPECT_EQ(cycles->count_power(), 0.5f);
  // Grey {1, 3, 1, 3}: mean 2, the half (samples 2 and 4) 3; |2 - 3| * 3 channels over
  // 1e-4 + sqrt(6).
  EXPECT_NEAR(evaluate(*cycles, grey({1, 3, 1, 3})), 3 / (1e-4 + std::sqrt(6.0)), 1e-6);
  // Samples that agree in both halves have converged.
  EXPECT_NEAR(evaluate(*cycles, grey({1, 3, 3, 1})), 0, 1e-7);
  // One channel: R {0, 0.5} (mean 0.25, half 0.5), G and B 0.
  EXPECT_NEAR(evaluate(*cycles, {hit(RGB(0, 0, 0)), hit(RGB(0.5f, 0, 0))}),
              0.25 / (1e-4 + std::sqrt(0.25)), 1e-6);
}

TEST(NodeSummary, HalfMeanIsEverySecondSample) {
  NodeSummary s = NodeSummary::of(grey({1, 2, 3, 4, 5}), kHalfMean);
  EXPECT_FLOAT_EQ(s.half_mean_color().r, 3);  // samples 2 and 4
  NodeSummary t = NodeSummary::of(grey({10, 20}), kHalfMean);
  s.merge(t);
  EXPECT_FLOAT_EQ(s.half_mean_color().g, (2 + 4 + 20) / 3.0f);
}

}  // namespace
}  // namespace entropic
