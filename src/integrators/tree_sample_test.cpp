#include "integrators/tree_sample.h"

#include <gtest/gtest.h>

#include <bit>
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
  const TreeSample s = TreeSample::of(c, 17, 255, 0.9f);
  EXPECT_EQ(s.cell_x, 17);
  EXPECT_EQ(s.cell_y, 255);
  for (int k = 0; k < 3; ++k)  // round to nearest: half a unit of the 11th bit
    EXPECT_NEAR(s.color()[k], c[k], c[k] * std::ldexp(1.0f, -11)) << k;
  // Exact where the value has at most 11 significant bits.
  EXPECT_EQ(TreeSample::of(RGB(0.5f, 1.0f, 1536.0f), 0, 0, 1).color(), RGB(0.5f, 1.0f, 1536.0f));
}

// The record's own conversion rounds as Imath's does (to nearest, ties to even): on every
// 997th float of [0, 65504], and on every half, every tie between two consecutive halves and
// the floats either side of each (the subnormals and the exponent steps among them).
TEST(TreeSample, ConvertsEachComponentAsImathDoes) {
  auto check = [](float v) {
    const Imath::half kept = TreeSample::of(RGB(v, 0, 0), 0, 0, 1).r;
    ASSERT_EQ(kept.bits(), Imath::half(v).bits()) << v;
  };
  const uint32_t largest = std::bit_cast<uint32_t>(65504.0f);
  for (uint32_t f = 0; f <= largest; f += 997) check(std::bit_cast<float>(f));
  for (int h = 0; h <= 0x7bff; ++h) {
    Imath::half a, b;
    a.setBits(uint16_t(h));
    b.setBits(uint16_t(std::min(h + 1, 0x7bff)));
    const float mid = (float(a) + float(b)) / 2;  // a tie, exact in float
    for (float v : {float(a), mid})
      for (float d : {-1.0f, 0.0f, 1.0f}) {
        const float w = d < 0 ? std::nextafter(v, 0.0f) : d > 0 ? std::nextafter(v, 65504.0f) : v;
        check(w);
      }
  }
}

TEST(TreeSample, ClampsLargeFiniteValuesAndKeepsInvalidOnesInvalid) {
  const TreeSample big = TreeSample::of(RGB(1e6f, 0, 0), 0, 0, 1);
  EXPECT_EQ(big.color().r, 65504.0f);
  EXPECT_TRUE(is_valid_radiance(big.color()));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(is_valid_radiance(TreeSample::of(RGB(nan, 0, 0), 0, 0, 1).color()));
  EXPECT_FALSE(is_valid_radiance(TreeSample::of(RGB(0, inf, 0), 0, 0, 1).color()));
  EXPECT_FALSE(is_valid_radiance(TreeSample::of(RGB(0, 0, -1), 0, 0, 1).color()));
}

// The weight's sign rides in r's sign bit: the colour reads back unsigned, invalid colours stay
// invalid with either sign, and -0 is kept as 0 so that it does not read as a negative weight.
TEST(TreeSample, KeepsTheFilterWeightsSignApartFromTheColour) {
  const TreeSample negative = TreeSample::of(RGB(0.25f, 2, 3), 4, 5, -0.7f);
  EXPECT_EQ(negative.weight(), -1.0f);
  EXPECT_EQ(negative.color(), RGB(0.25f, 2, 3));
  EXPECT_EQ(TreeSample::of(RGB(0.25f, 2, 3), 4, 5, 1.3f).weight(), 1.0f);
  EXPECT_EQ(TreeSample::of(RGB(0.25f, 2, 3), 4, 5, 0).weight(), 1.0f);
  const TreeSample zero = TreeSample::of(RGB(-0.0f, 0, 0), 0, 0, 1);
  EXPECT_EQ(zero.weight(), 1.0f);
  EXPECT_FALSE(std::signbit(zero.color().r));
  for (float w : {-1.0f, 1.0f}) {
    const TreeSample invalid = TreeSample::of(RGB(-1, 0.5f, 0.5f), 0, 0, w);
    EXPECT_FALSE(is_valid_radiance(invalid.color())) << w;
    EXPECT_EQ(invalid.weight(), w);
  }
}

}  // namespace
}  // namespace entropic
