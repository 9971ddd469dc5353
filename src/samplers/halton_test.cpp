#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "samplers/halton_index.h"
#include "samplers/primes.h"
#include "samplers/radical_inverse.h"
#include "samplers/sampler_test_util.h"

namespace entropic {
namespace {

using testing::make_sampler;

TEST(Primes, FirstThousand) {
  std::span<const int> p = primes();
  ASSERT_EQ(p.size(), size_t(kPrimeTableSize));
  EXPECT_EQ(std::vector<int>(p.begin(), p.begin() + 10),
            (std::vector<int>{2, 3, 5, 7, 11, 13, 17, 19, 23, 29}));
  EXPECT_EQ(p[99], 541);
  EXPECT_EQ(p[999], 7919);
}

TEST(RadicalInverse, HandComputedValues) {
  EXPECT_EQ(radical_inverse(0, 0), 0.0f);
  EXPECT_EQ(radical_inverse(0, 1), 0.5f);
  EXPECT_EQ(radical_inverse(0, 2), 0.25f);
  EXPECT_EQ(radical_inverse(0, 3), 0.75f);
  EXPECT_EQ(radical_inverse(0, 6), 0.375f);  // 110 -> 0.011
  EXPECT_FLOAT_EQ(radical_inverse(1, 1), 1 / 3.0f);
  EXPECT_FLOAT_EQ(radical_inverse(1, 2), 2 / 3.0f);
  EXPECT_FLOAT_EQ(radical_inverse(1, 3), 1 / 9.0f);
  EXPECT_FLOAT_EQ(radical_inverse(1, 5), 7 / 9.0f);  // 12 -> 0.21
  EXPECT_FLOAT_EQ(radical_inverse(2, 7), 0.44f);     // base 5: 12 -> 0.21 = 2/5 + 1/25
  // 6 is 110 in base 2: its three digits reversed are 011.
  EXPECT_EQ(inverse_radical_inverse(6, 2, 3), 3u);
  EXPECT_EQ(inverse_radical_inverse(5, 3, 2), 7u);  // 12 -> 21
}

// Permuting digits, and Owen's nested scrambling, keep the Halton dimension a
// (0,1)-sequence: the first b^k points fall one in each interval of length b^-k.
TEST(RadicalInverse, ScramblingKeepsOnePointPerElementaryInterval) {
  DigitPermutations perms(7);
  for (int base_index : {0, 1, 2, 10}) {
    const int base = primes()[base_index];
    const int n = base <= 5 ? base * base * base : base * base;
    std::set<int> permuted, owen;
    for (int a = 0; a < n; ++a) {
      permuted.insert(int(scrambled_radical_inverse(base_index, a, perms) * n));
      owen.insert(int(owen_scrambled_radical_inverse(base_index, a, 99) * n));
    }
    EXPECT_EQ(permuted.size(), size_t(n)) << base;
    EXPECT_EQ(owen.size(), size_t(n)) << base;
  }
  // Each digit's table is a permutation of the digit values, and seeds choose different ones.
  DigitPermutations other(8);
  for (int digit = 0; digit < perms.digit_count(3); ++digit) {
    std::vector<uint16_t> p(perms.permutation(3, digit), perms.permutation(3, digit) + 7);
    std::sort(p.begin(), p.end());
    EXPECT_EQ(p, (std::vector<uint16_t>{0, 1, 2, 3, 4, 5, 6}));
  }
  EXPECT_EQ(perms.digit_count(0), 24);  // 2^-24 is the last digit weight in base 2
  EXPECT_NE(scrambled_radical_inverse(5, 12345, perms), scrambled_radical_inverse(5, 12345, other));
}

// Each pixel's samples are the Halton points whose first two dimensions, scaled by 2^j and
// 3^k, fall in that pixel; every index belongs to exactly one (pixel, sample).
TEST(HaltonPixelIndexer, SamplesFallInTheirPixel) {
  HaltonPixelIndexer indexer({4, 3});
  ASSERT_EQ(indexer.scale(0), 4u);
  ASSERT_EQ(indexer.scale(1), 3u);
  std::set<uint64_t> seen;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      for (int i = 0; i < 5; ++i) {
        uint64_t index = indexer.index({x, y}, i);
        double u = radical_inverse(0, index) * 4.0, v = radical_inverse(1, index) * 3.0;
        EXPECT_EQ(int(u), x);
        EXPECT_EQ(int(v), y);
        EXPECT_EQ(index / 12, uint64_t(i));
        Point2 offset = indexer.pixel_offset(index);
        EXPECT_NEAR(offset.x, u - x, 1e-6);
        EXPECT_NEAR(offset.y, v - y, 1e-6);
        seen.insert(index);
      }
  EXPECT_EQ(seen.size(), 60u);
  // Scales are capped at 128 (2^7) and 243 (3^5, the first power of 3 above 128).
  HaltonPixelIndexer large({1920, 100});
  EXPECT_EQ(large.scale(0), 128u);
  EXPECT_EQ(large.scale(1), 243u);
  uint64_t index = large.index({1000, 77}, 2);
  EXPECT_EQ(int(radical_inverse(0, index) * 128), 1000 % 128);
  EXPECT_EQ(int(radical_inverse(1, index) * 243.0), 77);
}

// With no randomisation and a one-pixel film, sample i is the i-th Halton point: bases 2
// and 3 give the film position, then 5, 7, 11, ... the following dimensions.
TEST(HaltonSampler, UnrandomizedIsTheHaltonSequence) {
  auto s = make_sampler("halton", {string_param("randomization", "none")}, {1, 1});
  s->start_pixel_sample({0, 0}, 1);
  Point2 film = s->get_pixel_2d();
  EXPECT_EQ(film.x, 0.5f);
  EXPECT_FLOAT_EQ(film.y, 1 / 3.0f);
  EXPECT_FLOAT_EQ(s->get_1d(), 1 / 5.0f);
  Point2 u = s->get_2d();
  EXPECT_FLOAT_EQ(u.x, 1 / 7.0f);
  EXPECT_FLOAT_EQ(u.y, 1 / 11.0f);
  s->start_pixel_sample({0, 0}, 5);
  film = s->get_pixel_2d();
  EXPECT_EQ(film.x, 0.625f);  // 101 -> 0.101
  EXPECT_FLOAT_EQ(film.y, 7 / 9.0f);
  EXPECT_FLOAT_EQ(s->get_1d(), 1 / 25.0f);  // 10 -> 0.01
  // Dimensions wrap around to 2 after the last prime.
  s->start_pixel_sample({0, 0}, 1, kPrimeTableSize);
  EXPECT_FLOAT_EQ(s->get_1d(), 1 / 5.0f);
}

TEST(HaltonSampler, FilmPositionsStratifyThePixel) {
  // 4 x 3 film: pixel (2, 1) owns Halton indices offset + 12 i. Their film positions are
  // the next digits, so the first 6 samples fill the 2 x 3 grid of sub-cells once each.
  auto s = make_sampler("halton", {int_param("pixelsamples", 6)}, {4, 3});
  std::set<int> cells;
  for (int i = 0; i < 6; ++i) {
    s->start_pixel_sample({2, 1}, i);
    Point2 p = s->get_pixel_2d();
    cells.insert(int(p.x * 2) + 2 * int(p.y * 3));
  }
  EXPECT_EQ(cells.size(), 6u);
}

}  // namespace
}  // namespace entropic
