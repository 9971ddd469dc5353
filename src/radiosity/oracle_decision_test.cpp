// Each oracle's refine/accept decision, rho_i tau_ij B_j >= epsilon (eq. 5.11), on element
// pairs whose answer is known, with samples from the real FormFactorSampler and PatchScene.
//
// Receiver i: the unit square at z = 0 facing up; source j: the unit square at z = 5 facing
// down (A_i = A_j = 1). For unoccluded x, y the kernel is F = d^2 / (pi r^4) with d = 5 and
// r^2 = 25 + dx^2 + dy^2 in [25, 27], so every unblocked F_k lies in
//     [a, b] = [25 / (729 pi), 1 / (25 pi)] = [0.010916, 0.012732]:
// a smooth kernel. In the blocked scene a sheet at z = 0.05 over x < 0.5 hides j from the
// receiver points with x < 0.49 and none of it from those with x > 0.51 (a segment crosses
// z = 0.05 within 0.01 of its receiver end), so each F_k is 0 or in [a, b]. In the open scene
// the same sheet lies below the receiver, where it hides nothing: both scenes have the same
// A_T. Each oracle's kernel is bounded above on the open pair and below on the blocked one
// (given at least one zero and one nonzero sample, m of the N = 10 nonzero, 1 <= m <= 9),
// and an epsilon between the two bounds refines the blocked pair only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "radiosity/form_factor.h"
#include "radiosity/oracle_test_util.h"
#include "radiosity/solver.h"
#include "radiosity/test_scenes.h"

namespace entropic {
namespace {

using test::quad;

const double kA = 25 / (729 * M_PI), kB = 1 / (25 * M_PI);
const int kN = 10;  // the default lines of every oracle below

std::vector<Patch> pair_with_sheet(float sheet_z, float distance = 5) {
  return {quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}),
          quad({0, 0, distance}, {0, 1, distance}, {1, 1, distance}, {1, 0, distance}),
          quad({-2, -2, sheet_z}, {0.5f, -2, sheet_z}, {0.5f, 3, sheet_z}, {-2, 3, sheet_z})};
}

// Receiver 0 and source 1 of a scene, as the stochastic solver evaluates them.
class Pair {
 public:
  explicit Pair(std::vector<Patch> patches)
      : scene_(std::move(patches), {true, true, false}), tree_(scene_.patches()) {}

  FormFactorSamples samples(const Oracle& oracle) const {
    FormFactorSamples s;
    FormFactorSampler(scene_, 1).sample(tree_[0], tree_[1], oracle.lines(), oracle.points(), &s);
    return s;
  }
  double kernel(const Oracle& oracle) const {
    FormFactorSamples s = samples(oracle);
    return oracle.kernel(
        OracleInput{tree_[0].area, tree_[1].area, scene_.total_area(), s.F, s.point_factors});
  }
  // rho_i tau_ij B_j >= epsilon, with the receiver's reflectance as a luminance (as the solver
  // reads it [A24]) and B_j = 1.
  bool refines(const Oracle& oracle, double epsilon) const {
    return scalar_of(scene_.patches()[0].reflectance) * kernel(oracle) >= epsilon;
  }
  double total_area() const { return scene_.total_area(); }

 private:
  PatchScene scene_;
  ElementTree tree_;
};

struct Bounds {
  const char* oracle;
  double open_max;     // the kernel of the open pair is below this
  double blocked_min;  // the kernel of the blocked pair is above this
};

// The bounds, with A_i = A_j = 1 and the blocked pair's m nonzero samples (mu = m / N):
//  ks: open <= b - a. Blocked: max{F^max - F, F - 0} >= F^max / 2 >= a / 2.
//  is: open: h(F_ij), h(F^min_ij), h(F^max_ij) at points of [a, b], where |h'| = -ln p - 1 <=
//      -ln a - 1, so <= (b - a)(-ln a - 1). Blocked: h(0) = 0 and, by the triangle inequality,
//      max{|h(F_ij)|, |h(F^max_ij) - h(F_ij)|} >= h(F^max_ij) / 2 >= h(a) / 2 (h increases
//      up to 1/e).
//  rs: open: every point factor in [a, b], so <= b - a. Blocked: some point factor is 0 and
//      some >= a (checked below), so >= a / 2.
//  mi: (1 / A_T) times a Jensen gap of h. Open: <= max|h''| (b - a)^2 / 8 = (b - a)^2 / (8a).
//      Blocked: by Jensen over the nonzero samples (mean G >= a),
//      gap >= h(mu G) - mu h(G) = mu G ln(1/mu) >= 0.9 ln(10/9) a.
//  kl, cs, hl: chi2 = Var(F) / mean(F)^2 <= ((b - a)^2 / 4) / a^2 on the open pair, and
//      D_KL <= ln(1 + chi2) <= chi2 nats, D_h2 <= D_KL / 2; F^ <= N b. So kl <= N b chi2 / ln 2,
//      cs <= N b chi2, hl <= N b chi2 / 2. Blocked: F^ >= m a, H(p) <= log2 m,
//      sum p^2 >= 1/m, sum sqrt p <= sqrt m: kl >= m a log2(N/m) >= 9 a log2(10/9),
//      cs >= m a (N/m - 1) >= a, hl >= m a (1 - sqrt(m/N)) >= 9 a (1 - sqrt 0.9).
//  vt: the biased variance of the F_k. Open <= (b - a)^2 / 4. Blocked >= mu (1 - mu) a^2
//      >= 0.09 a^2.
std::vector<Bounds> bounds(double total_area) {
  double chi2 = std::pow(kB - kA, 2) / (4 * kA * kA);
  auto h = [](double p) { return -p * std::log(p); };
  return {
      {"ks", kB - kA, kA / 2},
      {"is", (kB - kA) * (-std::log(kA) - 1), h(kA) / 2},
      {"rs", kB - kA, kA / 2},
      {"mi", std::pow(kB - kA, 2) / (8 * kA) / total_area,
       0.9 * std::log(10 / 9.0) * kA / total_area},
      {"kl", kN * kB * chi2 / std::log(2.0), 9 * kA * std::log2(10 / 9.0)},
      {"cs", kN * kB * chi2, kA},
      {"hl", kN * kB * chi2 / 2, 9 * kA * (1 - std::sqrt(0.9))},
      {"vt", std::pow(kB - kA, 2) / 4, 0.09 * kA * kA},
  };
}

TEST(OracleDecision, SmoothPairIsAcceptedHalfOccludedPairRefined) {
  Pair open(pair_with_sheet(-1)), blocked(pair_with_sheet(0.05f));
  ASSERT_EQ(open.total_area(), blocked.total_area());
  for (const Bounds& b : bounds(open.total_area())) {
    SCOPED_TRACE(b.oracle);
    auto oracle = test::make_oracle(b.oracle);
    ASSERT_EQ(oracle->lines(), kN);
    // The premises of the bounds.
    for (float f : open.samples(*oracle).F) {
      EXPECT_GE(f, kA * (1 - 1e-5));
      EXPECT_LE(f, kB * (1 + 1e-5));
    }
    FormFactorSamples s = blocked.samples(*oracle);
    const std::vector<float>& shown = oracle->points() > 0 ? s.point_factors : s.F;
    ASSERT_EQ(*std::min_element(shown.begin(), shown.end()), 0);
    ASSERT_GE(*std::max_element(shown.begin(), shown.end()), kA * (1 - 1e-5));

    ASSERT_LT(b.open_max, b.blocked_min);
    EXPECT_LE(open.kernel(*oracle), b.open_max);
    EXPECT_GE(blocked.kernel(*oracle), b.blocked_min);
    // rho_i = 0.5, B_j = 1; epsilon at the geometric mean of the bounds.
    double epsilon = 0.5 * std::sqrt(b.open_max * b.blocked_min);
    EXPECT_FALSE(open.refines(*oracle, epsilon));
    EXPECT_TRUE(blocked.refines(*oracle, epsilon));
  }
}

// TI refines the links that carry information: with one line, the near pair (distance 1,
// r^2 in [1, 3], F_ij = F_1 in [1/(9 pi), 1/pi], below 1/e) has h(F_ij) >= h(1/(9 pi)) = 0.1182;
// the far one (distance 5) has F_ij <= 1/(25 pi) and h(F_ij) <= h(1/(25 pi)) = 0.0556.
TEST(OracleDecision, TransportedInformationRefinesTheStronglyCoupledPair) {
  auto ti = test::make_oracle("ti");
  Pair near(pair_with_sheet(-1, 1)), far(pair_with_sheet(-1, 5));
  auto h = [](double p) { return -p * std::log(p); };
  EXPECT_GE(near.kernel(*ti), h(1 / (9 * M_PI)));
  EXPECT_LE(far.kernel(*ti), h(1 / (25 * M_PI)));
  double epsilon = 0.5 * 0.08;
  EXPECT_TRUE(near.refines(*ti, epsilon));
  EXPECT_FALSE(far.refines(*ti, epsilon));
}

}  // namespace
}  // namespace entropic
