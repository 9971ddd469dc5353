// The channel measures on joint distributions known in closed form.
#include "complexity/channel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "complexity/test_scenes.h"

namespace entropic {
namespace {

using test::kCubeAdjacent;
using test::kCubeOpposite;

// The six faces of a closed unit cube, a_i = 1/6, with the analytic form factors.
std::vector<JointEntry> cube_joint() {
  std::vector<JointEntry> joint;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      if (i == j) continue;
      bool opposite = (i ^ 1) == j;  // faces 2k and 2k+1 are opposite
      joint.push_back({i, j, (opposite ? kCubeOpposite : kCubeAdjacent) / 6});
    }
  return joint;
}

TEST(Channel, CubeFormFactorsAreTheTextbookValues) {
  EXPECT_NEAR(kCubeAdjacent, 0.2000, 5e-5);
  EXPECT_NEAR(kCubeOpposite, 0.1998, 5e-5);
  EXPECT_NEAR(4 * kCubeAdjacent + kCubeOpposite, 1.0, 1e-6);  // the summation rule
}

TEST(Channel, CubeMeasuresByHand) {
  ChannelMeasures m = channel_measures(cube_joint(), 6);
  double HP = std::log2(6.0);
  double HS = -(4 * kCubeAdjacent * std::log2(kCubeAdjacent) +
                kCubeOpposite * std::log2(kCubeOpposite));
  // IS = sum_ij a_i F_ij log(F_ij / a_j) = sum_j F_j log(6 F_j) for every row alike.
  double IS = 4 * kCubeAdjacent * std::log2(6 * kCubeAdjacent) +
              kCubeOpposite * std::log2(6 * kCubeOpposite);
  EXPECT_NEAR(m.HP, HP, 1e-6);  // the analytic F_ij sum to 1 within 1e-7
  EXPECT_NEAR(m.HS, HS, 1e-6);  // 2.32193: a near-uniform row over five faces
  EXPECT_NEAR(m.IS, IS, 1e-6);
  EXPECT_NEAR(m.HJ, HP + HS, 1e-6);
  EXPECT_NEAR(m.HS, 2.32193, 1e-5);
  EXPECT_NEAR(m.IS, 0.26303, 1e-5);
}

TEST(Channel, IndependentJointHasNoInformation) {
  // F_ij = a_j (the sphere's channel): IS = 0, HS = HP.
  std::vector<double> a = {0.1, 0.2, 0.3, 0.4};
  std::vector<JointEntry> joint;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) joint.push_back({i, j, a[i] * a[j]});
  ChannelMeasures m = channel_measures(joint, 4);
  EXPECT_NEAR(m.IS, 0, 1e-12);
  EXPECT_NEAR(m.HS, m.HP, 1e-12);
  EXPECT_NEAR(m.HP, -(0.1 * std::log2(0.1) + 0.2 * std::log2(0.2) + 0.3 * std::log2(0.3) +
                      0.4 * std::log2(0.4)),
              1e-12);
}

// Grouping (eq. 2.74): merging cells loses exactly the entropy inside the merged blocks, and
// never raises IS. The fine joint is any symmetric one; the blocks are {0,1} and {2,3}.
TEST(Channel, GroupingIdentities) {
  const double w[4][4] = {{0.00, 0.10, 0.04, 0.06},
                          {0.10, 0.02, 0.05, 0.03},
                          {0.04, 0.05, 0.08, 0.12},
                          {0.06, 0.03, 0.12, 0.10}};
  double total = 0;
  for (auto& row : w)
    for (double v : row) total += v;
  std::vector<JointEntry> fine, coarse;
  double block[2][2] = {{0, 0}, {0, 0}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      fine.push_back({i, j, w[i][j] / total});
      block[i / 2][j / 2] += w[i][j] / total;
    }
  for (int I = 0; I < 2; ++I)
    for (int J = 0; J < 2; ++J) coarse.push_back({I, J, block[I][J]});
  ChannelMeasures f = channel_measures(fine, 4), c = channel_measures(coarse, 2);
  // H(fine) = H(blocks) + sum_B q_B H(inside B).
  double inside = 0;
  for (const JointEntry& e : fine) {
    double q = block[e.i / 2][e.j / 2];
    if (e.p > 0) inside -= e.p * std::log2(e.p / q);
  }
  EXPECT_NEAR(f.HJ, c.HJ + inside, 1e-12);
  // The chain's identities on symmetric joints: HJ = HP + HS and HP = HS + IS.
  for (const ChannelMeasures& m : {f, c}) {
    EXPECT_NEAR(m.HJ, m.HP + m.HS, 1e-12);
    EXPECT_NEAR(m.HP, m.HS + m.IS, 1e-12);
  }
  EXPECT_GE(f.IS, c.IS);
}

}  // namespace
}  // namespace entropic
