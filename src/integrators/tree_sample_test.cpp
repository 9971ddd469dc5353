#include "integrators/tree_sample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "integrators/ray_integrator.h"

namespace entropic {
namespace {

// The tree keeps every sample of every pixel under a budget: 8 bytes each at most (at 1080p
// and 64 samples per pixel, about 1 GB instead of the 31 bytes of its first record).
TEST(TreeSample, IsEightBytes) { EXPECT_LE(sizeof(TreeSample), 8u); }

TEST(TreeSample, KeepsEachComponentToElevenSignificantBits) {
  const RGB c(0.1234567f, 3.5e-3f, 250.75f);
  const TreeSample s = TreeSample::of(c, 17, 255);
  EXPECT_EQ(s.cell_x, 17);
  EXPECT_EQ(s.cell_y, 255);
  for (int k = 0; k < 3; ++k)  // round to nearest: half a unit of the 11th bit
    EXPECT_NEAR(s.color()[k], c[k], c[k] * std::ldexp(1.0f, -11)) << k;
  // Exact where the value has at most 11 significant bits.
  EXPECT_EQ(TreeSample::of(RGB(0.5f, 1.0f, 1536.0f), 0, 0).color(), RGB(0.5f, 1.0f, 1536.0f));
}

TEST(TreeSample, ClampsLargeFiniteValuesAndKeepsInvalidOnesInvalid) {
  const TreeSample big = TreeSample::of(RGB(1e6f, 0, 0), 0, 0);
  EXPECT_EQ(big.color().r, 65504.0f);
  EXPECT_TRUE(is_valid_radiance(big.color()));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(is_valid_radiance(TreeSample::of(RGB(nan, 0, 0), 0, 0).color()));
  EXPECT_FALSE(is_valid_radiance(TreeSample::of(RGB(0, inf, 0), 0, 0).color()));
  EXPECT_FALSE(is_valid_radiance(TreeSample::of(RGB(0, 0, -1), 0, 0).color()));
}

}  // namespace
}  // namespace entropic
