// Budget shares (integrators/sample_budget.h) on hand-computed cases.
#include "integrators/sample_budget.h"

#include <gtest/gtest.h>

#include <numeric>

namespace entropic {
namespace {

TEST(SampleBudget, ProportionalSharesRoundByLargestRemainder) {
  // 10 in proportion 1 : 2 : 3 is 1.67, 3.33, 5: the largest remainder (0.67) gets the spare.
  EXPECT_EQ(proportional_shares({1, 2, 3}, 10, {100, 100, 100}), (std::vector<int>{2, 3, 5}));
}

TEST(SampleBudget, ProportionalSharesPassACappedExcessOn) {
  // 12 as 1 : 1 : 2 is 3, 3, 6; the last is capped at 4, so its 2 go to the others.
  EXPECT_EQ(proportional_shares({1, 1, 2}, 12, {100, 100, 4}), (std::vector<int>{4, 4, 4}));
  // More than the caps hold: each gets its cap.
  EXPECT_EQ(proportional_shares({1, 1}, 12, {2, 3}), (std::vector<int>{2, 3}));
}

TEST(SampleBudget, ProportionalSharesWithoutWeightsAreEven) {
  EXPECT_EQ(proportional_shares({0, 0, 0, 0}, 6, {9, 9, 9, 9}), (std::vector<int>{2, 2, 1, 1}));
}

TEST(SampleBudget, EqualPriorityCountsAreProportionalToTheSpread) {
  // Spreads 1, 2, 3, 0 with 2 first samples and a total of 20: the last pixel keeps its 2,
  // the others get spread / lambda with 6 / lambda = 18, lambda = 1/3: 3, 6, 9.
  std::vector<double> n = equal_priority_counts({1, 2, 3, 0}, {2, 2, 2, 2}, 10, 20, 1);
  ASSERT_EQ(n.size(), 4u);
  EXPECT_NEAR(n[0], 3, 1e-6);
  EXPECT_NEAR(n[1], 6, 1e-6);
  EXPECT_NEAR(n[2], 9, 1e-6);
  EXPECT_EQ(n[3], 2);
}

TEST(SampleBudget, EqualPriorityCountsClampAtMaxSpp) {
  // maxspp 8 holds the third at 8: 3 / lambda = 20 - 8 - 2 = 10, lambda = 0.3.
  std::vector<double> n = equal_priority_counts({1, 2, 3, 0}, {2, 2, 2, 2}, 8, 20, 1);
  EXPECT_NEAR(n[0], 10.0 / 3, 1e-6);
  EXPECT_NEAR(n[1], 20.0 / 3, 1e-6);
  EXPECT_EQ(n[2], 8);
  EXPECT_EQ(n[3], 2);
  // Too big a total: the pixels with a spread reach maxspp, the sum falls short.
  n = equal_priority_counts({1, 0}, {2, 2}, 8, 100, 1);
  EXPECT_EQ(n[0], 8);
  EXPECT_EQ(n[1], 2);
}

TEST(SampleBudget, EqualPriorityCountsKeepWhatPixelsHave) {
  // Equal spreads, one pixel already at 8 of a total of 12: lambda = 1/4, so the first keeps
  // its 8 (more than 1 / lambda) and the second gets the other 4.
  std::vector<double> n = equal_priority_counts({1, 1}, {8, 2}, 16, 12, 1);
  EXPECT_EQ(n[0], 8);
  EXPECT_NEAR(n[1], 4, 1e-6);
}

TEST(SampleBudget, EqualValueCountsFallWithThePower) {
  // A value falling as 1/sqrt(n): spreads 1 and 2 are equal at n = level / lambda' with
  // level = spread^2, 1 / lambda' + 4 / lambda' = 10: 2 and 8 (values 1/sqrt(2) = 2/sqrt(8)).
  std::vector<double> n = equal_priority_counts({1, 2}, {1, 1}, 100, 10, 0.5f);
  EXPECT_NEAR(n[0], 2, 1e-6);
  EXPECT_NEAR(n[1], 8, 1e-6);
}

TEST(SampleBudget, EqualValueCountsWithoutAPowerFillTheHighestToMaxSpp) {
  // A value that does not fall with n: the highest pixel goes to maxspp 8; the next as well
  // would make 18 > 16, so the sum stays at 12.
  std::vector<double> n = equal_priority_counts({3, 2, 1}, {2, 2, 2}, 8, 16, 0);
  EXPECT_EQ(n, (std::vector<double>{8, 2, 2}));
}

}  // namespace
}  // namespace entropic
