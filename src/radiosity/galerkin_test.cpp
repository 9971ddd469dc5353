// Galerkin hierarchical radiosity on closed boxes, where the answers are known. Where a
// tolerance is not exact it adds up:
//  - the iterations' tail: they stop when the total power changes by less than 1e-3, and the
//    change shrinks by about rho per iteration, so at most 1e-3 rho / (1 - rho) is missing;
//  - form-factor noise: the links' F are Monte Carlo estimates (16 lines each here); over
//    twenty seeds the total power of these boxes scatters by 0.2% (one standard deviation);
//  - the hierarchy: a link gathers its source's mean radiosity over its receiver's mean form
//    factor, so where radiosity and form factors vary together (corners) the total is off by
//    a discretisation term, +0.4% in these boxes, that shrinks as the mesh refines.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "core/test_params.h"
#include "radiosity/solver.h"
#include "radiosity/test_scenes.h"

namespace entropic {
namespace {

std::shared_ptr<const Oracle> tp(int lines) {
  return oracle_registry().create("tp", ParamDict({int_param("lines", lines)}), OracleContext{},
                                  FileLoc{});
}

double total_power(const ElementTree& tree) {
  double sum = 0;
  for (int p = 0; p < tree.patch_count(); ++p) sum += tree[p].radiosity.r * tree[p].area;
  return sum;
}

SolverSettings settings(size_t target, int seed = 0) {
  SolverSettings s;
  s.target_elements = target;
  s.min_area = 1e-4;
  s.seed = uint64_t(seed);
  s.quiet = true;
  return s;
}

// The inside of the unit cube with a reflectance per wall and the ceiling emitting.
std::vector<Patch> coloured_box() {
  std::vector<Patch> box = test::closed_box(RGB(0.5f), 1, RGB(4));
  const float rho[6] = {0.7f, 0.5f, 0.8f, 0.3f, 0.6f, 0.4f};
  for (int i = 0; i < 6; ++i) box[i].reflectance = RGB(rho[i], 0.9f * rho[i], 0.8f * rho[i]);
  return box;
}

// In a closed box of uniform rho every emitted watt is reflected rho, rho^2, ... times:
// sum B A = Phi_e / (1 - rho) = 7.5. Tolerance: 0.15% tail + 4 x 0.2% noise + 0.5% hierarchy.
TEST(GalerkinRadiosity, ClosedBoxBalancesPower) {
  const float rho = 0.6f;
  PatchScene scene(test::closed_box(RGB(rho), 1, RGB(3)), std::vector<bool>(6, true));
  ElementTree tree(scene.patches());
  SolverStats stats = solve_galerkin(scene, tree, *tp(16), settings(1000));
  double expected = 3 / (1 - rho);
  EXPECT_NEAR(total_power(tree), expected, 0.015 * expected);
  EXPECT_GE(stats.rounds, 2);
  EXPECT_GT(stats.links, 1000u);
  EXPECT_GT(stats.iterations, 10);  // rho^10 = 0.006: fewer could not have converged
}

// Every patch emitting E with reflectance rho: B = E / (1 - rho) = 2 everywhere in the limit.
// The total and each patch's mean are exact up to the terms above (1%, 1.5%: a patch's own
// noise is larger than the total's). The refinement bounds the power a link carries, not a
// small leaf's relative error, so leaves in the corners, gathering from ancestors' links over
// which their own form factors vary most, are off by up to 31% at 3000 elements: the leaves
// are within 35% and the area-weighted mean deviation within 3%.
TEST(GalerkinRadiosity, UniformFurnaceIsUniform) {
  const float rho = 0.5f;
  PatchScene scene(test::furnace_box(RGB(rho), RGB(1)), std::vector<bool>(6, true));
  ElementTree tree(scene.patches());
  solve_galerkin(scene, tree, *tp(16), settings(3000));
  double limit = 1 / (1 - rho);
  EXPECT_NEAR(total_power(tree) / 6, limit, 0.01 * limit);
  double deviation = 0;
  for (int e = 0; e < int(tree.size()); ++e) {
    const Element& element = tree[e];
    if (element.level == 0) {
      EXPECT_NEAR(element.radiosity.r, limit, 0.015 * limit) << "patch " << e;
    }
    if (!element.is_leaf()) continue;
    EXPECT_NEAR(element.radiosity.r, limit, 0.35 * limit) << "element " << e;
    deviation += std::abs(element.radiosity.r - limit) * element.area;
  }
  EXPECT_LT(deviation / (6 * limit), 0.03);
}

// Both solvers converge to the same per-patch radiosity. The stochastic one stops with about
// 1% of the power unshot; the bounces it still owes add about U rho / (1 - rho) to a patch
// whose unshot radiosity is U (each bounce about rho times the last, spread alike), with rho
// the box's mean. Tolerance 3%: four standard deviations of the difference (0.6% per patch
// over seeds, Galerkin's form-factor noise at 32 lines dominating the stochastic's at 10^6
// rays) and the hierarchy's term (up to +1% on a patch).
TEST(GalerkinRadiosity, AgreesWithStochasticRadiosity) {
  std::vector<Patch> box = coloured_box();
  PatchScene scene(box, std::vector<bool>(6, true));
  ElementTree galerkin(scene.patches()), stochastic(scene.patches());
  SolverSettings s = settings(1000);
  solve_galerkin(scene, galerkin, *tp(32), s);
  s.rays = 1000000;
  solve_stochastic(scene, stochastic, *tp(1), s);
  for (int c = 0; c < 3; ++c) {
    double rho = 0;
    for (const Patch& p : box) rho += p.reflectance[c] / 6;
    for (int p = 0; p < 6; ++p) {
      const Element& root = stochastic[p];
      double expected = root.radiosity[c] + root.unshot[c] * rho / (1 - rho);
      EXPECT_NEAR(galerkin[p].radiosity[c], expected, 0.03 * expected) << p << " " << c;
    }
  }
}

TEST(GalerkinRadiosity, TargetElementsWithinThreePercent) {
  for (size_t target : {100, 1000, 4000}) {
    PatchScene scene(test::closed_box(RGB(0.6f), 1, RGB(3)), std::vector<bool>(6, true));
    ElementTree tree(scene.patches());
    SolverSettings s = settings(target);
    s.min_area = 1e-6;
    SolverStats stats = solve_galerkin(scene, tree, *tp(1), s);
    EXPECT_NEAR(double(tree.leaf_count()), double(target), 0.03 * target) << target;
    EXPECT_GT(stats.epsilon, 0) << target;
  }
}

TEST(GalerkinRadiosity, SmallerEpsilonRefinesMore) {
  size_t leaves = 0;
  uint64_t links = 0;
  for (double epsilon : {1e-2, 1e-3, 1e-4}) {
    PatchScene scene(test::closed_box(RGB(0.6f), 1, RGB(3)), std::vector<bool>(6, true));
    ElementTree tree(scene.patches());
    SolverSettings s = settings(0);
    s.epsilon = epsilon;
    SolverStats stats = solve_galerkin(scene, tree, *tp(4), s);
    EXPECT_GT(tree.leaf_count(), leaves) << epsilon;
    EXPECT_GT(stats.links, links) << epsilon;
    EXPECT_EQ(stats.epsilon, epsilon);
    leaves = tree.leaf_count();
    links = stats.links;
  }
  EXPECT_GT(leaves, 100u);
}

struct Solution {
  std::vector<float> radiosity;  // every element's, channel by channel
  SolverStats stats;
};

Solution solve_with_threads(int threads, int seed) {
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, size_t(threads));
  PatchScene scene(coloured_box(), std::vector<bool>(6, true));
  ElementTree tree(scene.patches());
  Solution s;
  s.stats = solve_galerkin(scene, tree, *tp(4), settings(2000, seed));
  for (int e = 0; e < int(tree.size()); ++e)
    for (int c = 0; c < 3; ++c) s.radiosity.push_back(tree[e].radiosity[c]);
  return s;
}

TEST(GalerkinRadiosity, BitwiseIdenticalForOneAndTwoThreads) {
  Solution one = solve_with_threads(1, 0), two = solve_with_threads(2, 0);
  EXPECT_EQ(one.radiosity, two.radiosity);
  EXPECT_EQ(one.stats.links, two.stats.links);
  EXPECT_EQ(one.stats.oracle_calls, two.stats.oracle_calls);
  EXPECT_EQ(one.stats.form_factor_rays, two.stats.form_factor_rays);
  EXPECT_EQ(one.stats.epsilon, two.stats.epsilon);
  EXPECT_NE(two.radiosity, solve_with_threads(2, 1).radiosity);
}

}  // namespace
}  // namespace entropic
