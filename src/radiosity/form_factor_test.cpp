// Form factors by area-to-area sampling against closed forms. Each tolerance is about four
// standard errors of the estimate, sigma / sqrt(N) with sigma the sample deviation of
// A_j F_k measured on the same samples.
#include "radiosity/form_factor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radiosity/oracle.h"
#include "radiosity/test_scenes.h"

namespace entropic {
namespace {

using test::quad;

struct Estimate {
  double mean, std_error;
};

// F_ij between the roots of patches i and j with n lines.
Estimate estimate(const PatchScene& scene, const ElementTree& tree, int i, int j, int n,
                  uint64_t seed = 3) {
  FormFactorSampler sampler(scene, seed);
  FormFactorSamples s;
  sampler.sample(tree[i], tree[j], n, 0, &s);
  double a = tree[j].area, sum = 0, sum2 = 0;
  for (float f : s.F) {
    sum += a * f;
    sum2 += sqr(a * f);
  }
  double mean = sum / n, var = sum2 / n - mean * mean;
  return {mean, std::sqrt(var / n)};
}

// Two directly opposed parallel unit squares at distance 1 (Howell's catalogue, C-11).
TEST(FormFactor, ParallelUnitSquares) {
  std::vector<Patch> p{quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}),
                       quad({0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1})};
  PatchScene scene(p, {true, true});
  ElementTree tree(scene.patches());
  Estimate e = estimate(scene, tree, 0, 1, 400000);
  double x = 1, y = 1;  // side / distance
  double X = std::sqrt(1 + x * x), Y = std::sqrt(1 + y * y);
  double exact = 2 / (M_PI * x * y) *
                 (std::log(X * X * Y * Y / (1 + x * x + y * y)) / 2 +
                  x * Y * std::atan(x / Y) + y * X * std::atan(y / X) - x * std::atan(x) -
                  y * std::atan(y));
  EXPECT_NEAR(exact, 0.199825, 1e-5);
  EXPECT_NEAR(e.mean, exact, 4 * e.std_error + 1e-4);
}

// Two unit squares at a right angle sharing an edge (C-14): 0.200044. The kernel is unbounded
// at the shared edge; the distance bound keeps it finite at a bias well below the tolerance.
TEST(FormFactor, PerpendicularUnitSquaresWithACommonEdge) {
  std::vector<Patch> p{quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}),
                       quad({0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1})};
  PatchScene scene(p, {true, true});
  ElementTree tree(scene.patches());
  Estimate e = estimate(scene, tree, 0, 1, 400000);
  EXPECT_NEAR(e.mean, 0.200044, 4 * e.std_error + 2e-3);
}

// Reciprocity: A_i F_ij = A_j F_ji for a small square under a large tilted one.
TEST(FormFactor, Reciprocity) {
  std::vector<Patch> p{quad({0, 0, 0}, {0.5f, 0, 0}, {0.5f, 0.5f, 0}, {0, 0.5f, 0}),
                       quad({-1, -1, 2}, {-1, 2, 1.5f}, {2, 2, 1.5f}, {2, -1, 2})};
  PatchScene scene(p, {true, true});
  ElementTree tree(scene.patches());
  Estimate ij = estimate(scene, tree, 0, 1, 200000, 5);
  Estimate ji = estimate(scene, tree, 1, 0, 200000, 6);
  double a = tree[0].area * ij.mean, b = tree[1].area * ji.mean;
  double sigma = std::hypot(tree[0].area * ij.std_error, tree[1].area * ji.std_error);
  EXPECT_GT(ij.mean, 0.05);
  EXPECT_NEAR(a, b, 4 * sigma);
}

// A sheet at z = 1/2 over x < 1/2 between two opposed unit squares blocks a pair exactly when
// the segment crosses z = 1/2 at x < 1/2, i.e. x_bottom + x_top < 1. Mirroring x -> 1 - x
// maps those pairs onto the others with the same kernel, so it hides exactly half of F.
TEST(FormFactor, OccluderHidesHalfTheCoupling) {
  std::vector<Patch> open{quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}),
                          quad({0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1})};
  std::vector<Patch> blocked = open;
  blocked.push_back(quad({-5, -5, 0.5f}, {0.5f, -5, 0.5f}, {0.5f, 5, 0.5f}, {-5, 5, 0.5f}));
  PatchScene a(open, {true, true}), b(blocked, {true, true, false});
  ElementTree ta(a.patches()), tb(b.patches());
  Estimate fa = estimate(a, ta, 0, 1, 200000), fb = estimate(b, tb, 0, 1, 200000);
  EXPECT_NEAR(fb.mean, 0.5 * fa.mean, 4 * std::hypot(fb.std_error, 0.5 * fa.std_error));
}

// Lambert's formula under the centre of a unit square at distance 1: four times the closed
// form of a point below the corner of a parallel 1/2 x 1/2 rectangle, 0.239456.
TEST(FormFactor, PointToElementUnderASquare) {
  std::vector<Patch> p{
      quad({-0.5f, -0.5f, 1}, {-0.5f, 0.5f, 1}, {0.5f, 0.5f, 1}, {0.5f, -0.5f, 1})};
  PatchScene scene(p, {true});
  ElementTree tree(scene.patches());
  const Normal3& n = scene.patches()[0].normal;
  SurfacePoint below{{0, 0, 0}, {0, 0, 1}}, above{{0, 0, 2}, {0, 0, -1}};
  EXPECT_NEAR(FormFactorSampler::point_to_element(below, tree[0], n), 0.2394565, 1e-5);
  // The square faces down: a point above sees its back.
  EXPECT_EQ(FormFactorSampler::point_to_element(above, tree[0], n), 0.0f);
}

// An element that straddles the point's tangent plane counts with its front part only.
TEST(FormFactor, PointToElementClipsAtTheTangentPlane) {
  std::vector<Patch> p{quad({1, -0.5f, -1}, {1, -0.5f, 1}, {1, 0.5f, 1}, {1, 0.5f, -1}),
                       quad({1, -0.5f, 0}, {1, -0.5f, 1}, {1, 0.5f, 1}, {1, 0.5f, 0})};
  PatchScene scene(p, {true, true});
  ElementTree tree(scene.patches());
  SurfacePoint x{{0, 0, 0}, {0, 0, 1}};
  float whole = FormFactorSampler::point_to_element(x, tree[0], scene.patches()[0].normal);
  float upper = FormFactorSampler::point_to_element(x, tree[1], scene.patches()[1].normal);
  EXPECT_GT(upper, 0.05f);
  EXPECT_NEAR(whole, upper, 1e-6);
}

// The links' estimate against the closed forms above. Its terms lie in [0, 1/2], so their
// deviation is at most 1/4 and four standard errors of 100000 lines are below 3.2e-3.
TEST(FormFactor, TransferMatchesClosedForms) {
  std::vector<Patch> p{quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}),
                       quad({0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}),
                       quad({0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1})};
  PatchScene scene(p, {true, true, true});
  ElementTree tree(scene.patches());
  FormFactorSampler sampler(scene, 2);
  FormFactorSamples s;
  auto points = [&](int i) { return ElementPoints(tree[i], scene.patches()[i].normal); };
  EXPECT_NEAR(sampler.transfer(points(0), points(1), 100000, &s), 0.199825, 3.2e-3);
  EXPECT_NEAR(sampler.transfer(points(0), points(2), 100000, &s), 0.200044, 3.2e-3);
}

// "tp": rho_i A_i F_ij B_j's kernel A_i A_j mean(F_k), computed by hand.
TEST(Oracle, TransportedPowerKernel) {
  auto tp = oracle_registry().create("tp", ParamDict(), OracleContext{}, FileLoc{});
  EXPECT_EQ(tp->lines(), 1);
  std::vector<float> F{0.1f, 0.3f};
  OracleInput in{2.0, 0.5, 10.0, F, {}};
  EXPECT_NEAR(tp->kernel(in), 2.0 * 0.5 * 0.2, 1e-7);
}

}  // namespace
}  // namespace entropic
