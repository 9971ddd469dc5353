#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "radiosity/oracle_test_util.h"
#include "radiosity/solver.h"
#include "radiosity/test_scenes.h"

namespace entropic {
namespace {

std::shared_ptr<const Oracle> tp() {
  return oracle_registry().create("tp", ParamDict(), OracleContext{}, FileLoc{});
}

double total_power(const ElementTree& tree) {
  double sum = 0;
  for (int e = 0; e < int(tree.size()); ++e)
    if (tree[e].is_leaf()) sum += tree[e].radiosity.r * tree[e].area;
  return sum;
}

SolverSettings settings(uint64_t rays, size_t target) {
  SolverSettings s;
  s.rays = rays;
  s.target_elements = target;
  s.min_area = 1e-4;
  s.quiet = true;
  return s;
}

// The white furnace of radiosity: in a closed box every ray lands, so each iteration passes
// on exactly the power it shoots and the total is Phi_e (1 + rho + ... + rho^K) after K
// reflected iterations, whatever the noise in where it lands, and whichever oracle ranks the
// splits (each meets the leaf budget).
class SolverWithEveryOracle : public ::testing::TestWithParam<const char*> {};

TEST_P(SolverWithEveryOracle, ClosedBoxConservesPower) {
  const float rho = 0.6f;
  PatchScene scene(test::closed_box(RGB(rho), 1, RGB(3)), std::vector<bool>(6, true));
  ElementTree tree(scene.patches());
  SolverStats stats =
      solve_stochastic(scene, tree, *test::make_oracle(GetParam()), settings(200000, 300));
  ASSERT_GE(stats.iterations, 3);
  double expected = 3 * (1 - std::pow(rho, stats.iterations + 1)) / (1 - rho);
  EXPECT_NEAR(total_power(tree), expected, 1e-3 * expected);
  EXPECT_NEAR(stats.unshot_fraction, std::pow(rho, stats.iterations), 1e-3);
  EXPECT_NEAR(double(tree.leaf_count()), 300, 0.03 * 300);
}

INSTANTIATE_TEST_SUITE_P(StochasticRadiosity, SolverWithEveryOracle,
                         ::testing::ValuesIn(test::kOracleNames),
                         [](const auto& info) { return std::string(info.param); });

// Every patch emitting E with reflectance rho: B = E / (1 - rho) everywhere in the limit;
// each leaf is within 10% of it (Monte Carlo noise and the unshot rest).
TEST(StochasticRadiosity, UniformFurnaceIsUniform) {
  const float rho = 0.5f;
  PatchScene scene(test::furnace_box(RGB(rho), RGB(1)), std::vector<bool>(6, true));
  ElementTree tree(scene.patches());
  SolverStats stats = solve_stochastic(scene, tree, *tp(), settings(400000, 200));
  double limit = 1 / (1 - rho);
  for (int e = 0; e < int(tree.size()); ++e) {
    if (!tree[e].is_leaf()) continue;
    EXPECT_NEAR(tree[e].radiosity.r, limit, 0.1 * limit) << "element " << e;
  }
  // The series stops after the iterations the ray budget allows.
  double mean = (1 - std::pow(rho, stats.iterations + 1)) / (1 - rho);
  EXPECT_NEAR(total_power(tree) / 6, mean, 1e-3 * mean);
}

std::vector<float> solve_with_threads(int threads, uint64_t seed) {
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, size_t(threads));
  PatchScene scene(test::closed_box(RGB(0.7f, 0.5f, 0.3f), 0, RGB(5)), std::vector<bool>(6, true));
  ElementTree tree(scene.patches());
  SolverSettings s = settings(100000, 500);
  s.seed = seed;
  solve_stochastic(scene, tree, *tp(), s);
  std::vector<float> values;
  for (int e = 0; e < int(tree.size()); ++e)
    for (int c = 0; c < 3; ++c) values.push_back(tree[e].radiosity[c]);
  return values;
}

TEST(StochasticRadiosity, BitwiseIdenticalForOneAndTwoThreads) {
  EXPECT_EQ(solve_with_threads(1, 0), solve_with_threads(2, 0));
  EXPECT_NE(solve_with_threads(2, 0), solve_with_threads(2, 1));
}

TEST(StochasticRadiosity, TargetElementsWithinThreePercent) {
  for (size_t target : {100, 1000, 4000}) {
    PatchScene scene(test::closed_box(RGB(0.6f), 1, RGB(3)), std::vector<bool>(6, true));
    ElementTree tree(scene.patches());
    SolverSettings s = settings(300000, target);
    s.min_area = 1e-6;
    solve_stochastic(scene, tree, *tp(), s);
    EXPECT_NEAR(double(tree.leaf_count()), double(target), 0.03 * target) << target;
  }
}

TEST(StochasticRadiosity, SmallerEpsilonRefinesMore) {
  size_t previous = 0;
  for (double epsilon : {1e-2, 1e-3, 1e-4}) {
    PatchScene scene(test::closed_box(RGB(0.6f), 1, RGB(3)), std::vector<bool>(6, true));
    ElementTree tree(scene.patches());
    SolverSettings s = settings(100000, 0);
    s.epsilon = epsilon;
    SolverStats stats = solve_stochastic(scene, tree, *tp(), s);
    EXPECT_GT(tree.leaf_count(), previous) << epsilon;
    EXPECT_EQ(stats.epsilon, epsilon);
    previous = tree.leaf_count();
  }
  EXPECT_GT(previous, 100u);
}

}  // namespace
}  // namespace entropic
