// The smoothness oracles ks (eq. 2.68) and rs (eq. 2.69) against kernels computed by hand,
// with A_i = 2, A_j = 0.5 and A_T = 10.
#include <gtest/gtest.h>

#include "radiosity/oracle_test_util.h"

namespace entropic {
namespace {

using test::Areas;
using test::kernel;

TEST(KernelSmoothness, HandValues) {
  EXPECT_EQ(test::make_oracle("ks")->lines(), 10);
  // F_k = (0.25, 0.75, 0, 1): F^avg = 0.5, max{1 - 0.5, 0.5 - 0} A_j = 0.5 * 0.5 = 0.25.
  EXPECT_NEAR(kernel("ks", {0.25f, 0.75f, 0.0f, 1.0f}), 0.25, 1e-12);
  // F_k = (1, 1, 1, 5): F^avg = 2, max{5 - 2, 2 - 1} * 0.5 = 1.5 (the other side wins).
  EXPECT_NEAR(kernel("ks", {1, 1, 1, 5}), 1.5, 1e-12);
  // F_k = (1, 3, 3, 3): F^avg = 2.5, max{3 - 2.5, 2.5 - 1} * 0.5 = 0.75.
  EXPECT_NEAR(kernel("ks", {1, 3, 3, 3}), 0.75, 1e-12);
  EXPECT_EQ(kernel("ks", {0.7f}), 0);
}

TEST(ReceivedRadiosity, HandValues) {
  auto rs = test::make_oracle("rs");
  EXPECT_EQ(rs->lines(), 10);
  EXPECT_EQ(rs->points(), 10);
  auto three_by_four = test::make_oracle("rs", {int_param("points", 3), int_param("lines", 4)});
  EXPECT_EQ(three_by_four->points(), 3);
  EXPECT_EQ(three_by_four->lines(), 4);
  // F_{x->j} = (0.125, 0.75, 0.25, 0.5): F_ij = their mean 0.40625;
  // max{0.40625 - 0.125, 0.75 - 0.40625} = max{0.28125, 0.34375} = 0.34375.
  EXPECT_NEAR(kernel(*rs, {}, Areas{}, {0.125f, 0.75f, 0.25f, 0.5f}), 0.34375, 1e-12);
  // F_{x->j} = (0.5, 0.5, 0.1): F_ij = 0.366667; max{0.266667, 0.133333} = 0.266667.
  EXPECT_NEAR(kernel(*rs, {}, Areas{}, {0.5f, 0.5f, 0.1f}), 1.1 / 3 - 0.1, 1e-7);
  // One point: F_ij = F_{x->j}.
  EXPECT_EQ(kernel(*rs, {}, Areas{}, {0.3f}), 0);
}

}  // namespace
}  // namespace entropic
