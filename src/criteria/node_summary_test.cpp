// Node summaries: invalid samples are dropped and counted, misses, merging, node importance.
#include "criteria/node_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "criteria/criterion.h"
#include "criteria/criterion_test_util.h"

namespace entropic {
namespace {

using testing::hit;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(NodeSummary, DropsAndCountsUnusableRadiance) {
  NodeSummary s(kChannelStats | kLuminanceStats);
  EXPECT_TRUE(s.add(hit(RGB(1, 2, 3))));
  EXPECT_FALSE(s.add(hit(RGB(-0.5f, 1, 1))));
  EXPECT_FALSE(s.add(hit(RGB(1, kNaN, 1))));
  EXPECT_FALSE(s.add(hit(RGB(1, 1, kInfinity))));
  EXPECT_TRUE(s.add(hit(RGB(3, 2, 1))));
  EXPECT_EQ(s.count(), 2);
  EXPECT_EQ(s.dropped(), 3);
  EXPECT_EQ(s.mean_color(), RGB(2, 2, 2));
  EXPECT_EQ(s.channels()[0].max, 3);
  EXPECT_NEAR(s.luminance().mean(), 2, 1e-6);
}

// Luminance moments: the same count, sums of values and squares, min and max as the full
// statistics (luminances 1, 2 and 6: sum 9, squares 41), without the log and root sums; the
// full statistics cover them, not the other way round, and cs-sqrt reads only them.
TEST(NodeSummary, LuminanceMomentsAreThoseOfTheFullStatistics) {
  NodeSummary moments(kLuminanceMoments), full(kLuminanceStats);
  for (float y : {1.0f, 2.0f, 6.0f}) {
    moments.add(hit(RGB(y)));
    full.add(hit(RGB(y)));
  }
  const ValueStats& m = moments.luminance();
  EXPECT_EQ(m.count, 3);
  EXPECT_NEAR(m.sum, 9, 1e-5);
  EXPECT_NEAR(m.sum_squares, 41, 1e-4);
  EXPECT_EQ(m.min, full.luminance().min);
  EXPECT_EQ(m.max, full.luminance().max);
  EXPECT_EQ(m.sum_sqrt, 0);
  EXPECT_GT(full.luminance().sum_sqrt, 0);
  EXPECT_TRUE(covers(kLuminanceStats, kLuminanceMoments));
  EXPECT_FALSE(covers(kLuminanceMoments, kLuminanceStats));
  auto cs = testing::make_criterion("cs-sqrt");
  EXPECT_EQ(cs->quantities(), kLuminanceMoments);
  EXPECT_EQ(cs->evaluate(moments, node_info(moments, 1)), cs->evaluate(full, node_info(full, 1)));
}

TEST(NodeSummary, GeometryAndDepthAreCheckedOnlyWhenRead) {
  CriterionSample bad_geometry = hit(RGB(1), kNaN);
  CriterionSample negative_depth = hit(RGB(1), 1, -2);
  CriterionSample nan_depth = hit(RGB(1), 1, kNaN);
  NodeSummary colour_only(kChannelStats);
  EXPECT_TRUE(colour_only.add(bad_geometry));
  EXPECT_TRUE(colour_only.add(negative_depth));
  NodeSummary geometry(kGeometryStats);
  EXPECT_FALSE(geometry.add(bad_geometry));
  EXPECT_FALSE(geometry.add(hit(RGB(1), -1)));
  EXPECT_FALSE(geometry.add(negative_depth));
  EXPECT_FALSE(geometry.add(nan_depth));
  NodeSummary depth(kDepthRange);
  EXPECT_TRUE(depth.add(bad_geometry));  // geometry not read
  EXPECT_FALSE(depth.add(nan_depth));
  EXPECT_EQ(geometry.dropped(), 4);
}

TEST(NodeSummary, MissesHaveZeroGeometryAndNoDepth) {
  NodeSummary s(kGeometryStats | kDepthRange);
  s.add(hit(RGB(1), 0.5f, 2));
  s.add(CriterionSample{RGB(1), kNaN, kInfinity});  // a miss: its geometry is ignored
  s.add(hit(RGB(1), 0.25f, 4));
  EXPECT_EQ(s.dropped(), 0);
  EXPECT_EQ(s.geometry().count, 3);
  EXPECT_EQ(s.geometry().min, 0);
  EXPECT_DOUBLE_EQ(s.geometry().sum, 0.75);
  EXPECT_EQ(s.depth().hits, 2);
  EXPECT_EQ(s.depth().misses, 1);
  EXPECT_EQ(s.depth().min, 2);
  EXPECT_EQ(s.depth().max, 4);
}

TEST(NodeSummary, MergeOfQuadrantsEqualsTheWhole) {
  std::vector<CriterionSample> a{hit(RGB(1, 0, 2), 1, 3), hit(RGB(0.5f), 2, 1)};
  std::vector<CriterionSample> b{hit(RGB(4, 1, 0), 0.5f, 7), hit(RGB(-1), 1, 1)};
  std::vector<CriterionSample> all = a;
  all.insert(all.end(), b.begin(), b.end());
  NodeSummary merged = NodeSummary::of(a, kAllQuantities);
  merged.merge(NodeSummary::of(b, kAllQuantities));
  NodeSummary whole = NodeSummary::of(all, kAllQuantities);
  EXPECT_EQ(merged.count(), 3);
  EXPECT_EQ(merged.dropped(), 1);
  EXPECT_EQ(merged.mean_color(), whole.mean_color());
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(merged.channels()[c].sum, whole.channels()[c].sum);
  EXPECT_DOUBLE_EQ(merged.geometry().sum_x_log2_x, whole.geometry().sum_x_log2_x);
  EXPECT_EQ(merged.depth().max, 7);
  EXPECT_THROW(merged.merge(NodeSummary(kChannelStats)), std::logic_error);
}

TEST(NodeInfo, ImportanceShrinksByFourPerLevel) {
  // Eq. 4.21: q_n = mean_n / 4^(n-1); a pixel's importance is its mean.
  NodeSummary s = NodeSummary::of(testing::grey({1, 3}), kNoQuantities);
  EXPECT_EQ(node_info(s, 1).importance, RGB(2));
  EXPECT_EQ(node_info(s, 3).importance, RGB(0.125f));
  EXPECT_THROW(node_info(s, 0), std::invalid_argument);
}

}  // namespace
}  // namespace entropic
