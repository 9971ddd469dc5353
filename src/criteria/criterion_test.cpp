// Properties every criterion must have, for every registered plugin, and the registry.
#include "criteria/criterion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "criteria/criterion_test_util.h"

namespace entropic {
namespace {

using namespace testing;

const std::vector<std::string> kAll{"cc",      "ic", "ct",      "pv", "ec",     "kl",
                                    "kl-sqrt", "cs", "cs-sqrt", "hl", "hl-sqrt"};

TEST(CriterionRegistry, ListsEveryCriterionAndTheThesisNames) {
  EXPECT_EQ(criterion_registry().kind(), "criterion");
  EXPECT_EQ(criterion_registry().names(),
            "cc, cs, cs-sqrt, ct, cycles, ec, hl, hl-sqrt, ic, kl, kl-sqrt, pv");
  for (const auto& [alias, name] :
       std::vector<std::pair<std::string, std::string>>{{"KL", "kl"},
                                                        {"CS", "cs"},
                                                        {"HL", "hl"},
                                                        {"KL1/2", "kl-sqrt"},
                                                        {"CS1/2", "cs-sqrt"},
                                                        {"HL1/2", "hl-sqrt"}})
    EXPECT_EQ(criterion_registry().info(alias)->name, name) << alias;
  EXPECT_EQ(testing::creation_error("kl2", {}),
            "s.pbrt:1:5: error: unknown criterion 'kl2'; available: cc, cs, cs-sqrt, ct, cycles, "
            "ec, hl, hl-sqrt, ic, kl, kl-sqrt, pv");
}

class EveryCriterion : public ::testing::TestWithParam<std::string> {
 protected:
  std::shared_ptr<const Criterion> c = make_criterion(GetParam());
};

TEST_P(EveryCriterion, StopsOnBlackNodes) {
  // All-zero radiance at equal depths and geometry: nothing to refine, at any level.
  EXPECT_EQ(evaluate(*c, grey({0, 0, 0, 0, 0, 0, 0, 0})), 0);
  EXPECT_EQ(evaluate(*c, grey({0, 0, 0, 0}), 3), 0);
  EXPECT_FALSE(c->refine(NodeSummary::of(grey({0, 0}), c->quantities()), NodeInfo{RGB(0)}));
}

TEST_P(EveryCriterion, ASingleSampleShowsNoContrast) {
  EXPECT_EQ(evaluate(*c, grey({5})), 0);
  // Two samples of which one is NaN leave one: stop, and the drop is counted.
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  NodeSummary s = NodeSummary::of(grey({0.1f, kNaN}), c->quantities());
  EXPECT_EQ(s.dropped(), 1);
  EXPECT_EQ(c->evaluate(s, node_info(s, 1)), 0);
}

TEST_P(EveryCriterion, RefinesAContrastyNodeInEveryScheme) {
  // A black node seen through a bright one (an edge: 0 and 1 in half of the samples each,
  // at different depths and geometry), as a pixel (batch, supersample) and a sub-pixel (tree).
  std::vector<CriterionSample> edge;
  for (int i = 0; i < 8; ++i) edge.push_back(i % 2 ? hit(RGB(1), 1, 1) : hit(RGB(0), 0.1f, 5));
  NodeSummary s = NodeSummary::of(edge, c->quantities());
  float pixel = c->evaluate(s, node_info(s, 1));
  EXPECT_GT(pixel, 0);
  EXPECT_TRUE(c->refine(s, node_info(s, 1), pixel));  // value >= epsilon refines
  EXPECT_FALSE(c->refine(s, node_info(s, 1), pixel * 1.001f));
  EXPECT_GT(c->evaluate(s, node_info(s, 2)), 0);
  // Samples with more quantities than needed work too; fewer are a programming error.
  EXPECT_EQ(c->evaluate(NodeSummary::of(edge, kAllQuantities), node_info(s, 1)), pixel);
  EXPECT_THROW(c->evaluate(NodeSummary(kNoQuantities), NodeInfo{}), std::logic_error);
}

TEST_P(EveryCriterion, RejectsABadEpsilon) {
  EXPECT_EQ(testing::creation_error(GetParam(), {float_param("epsilon", 0, 4)}),
            "s.pbrt:4:5: error: epsilon must be positive and finite, got 0");
  EXPECT_EQ(testing::creation_error(GetParam(), {float_param("epsilon", -1, 4)}),
            "s.pbrt:4:5: error: epsilon must be positive and finite, got -1");
  EXPECT_FLOAT_EQ(make_criterion(GetParam(), {float_param("epsilon", 0.5f)})->epsilon(), 0.5f);
}

INSTANTIATE_TEST_SUITE_P(Criteria, EveryCriterion, ::testing::ValuesIn(kAll), [](const auto& info) {
  std::string n = info.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
});

TEST(CriterionParams, UnknownParameterAndChoice) {
  EXPECT_EQ(testing::creation_error("kl", {float_param("alpha", 0.1f, 2)}),
            "s.pbrt:2:5: error: unknown parameter 'alpha' for criterion 'kl'; valid "
            "parameters: \"float epsilon\"");
  EXPECT_EQ(testing::creation_error("cc", {string_param("channels", "xyz", 3)}),
            "s.pbrt:3:5: error: unknown channels 'xyz'; valid values: rgb, luminance");
  EXPECT_EQ(testing::creation_error("ec", {string_param("weights", "equal", 3)}),
            "s.pbrt:3:5: error: unknown weights 'equal'; valid values: perceptual, mitchell");
}

}  // namespace
}  // namespace entropic
