#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "samplers/sampler_test_util.h"

namespace entropic {
namespace {

using testing::make_sampler;

// Every 2D dimension of a pixel's 12 samples (4 x 3 strata) visits each stratum exactly
// once, and so does every 1D dimension (12 strata); values stay inside their strata.
TEST(Stratified, EachStratumIsHitOncePerPixelAndDimension) {
  auto s = make_sampler("stratified", {int_param("xsamples", 4), int_param("ysamples", 3)});
  ASSERT_EQ(s->samples_per_pixel(), 12);
  for (Point2i pixel : {Point2i{0, 0}, Point2i{5, 3}, Point2i{15, 9}}) {
    std::set<int> film, lens, path_1d;
    std::vector<int> film_order, lens_order;
    for (int i = 0; i < 12; ++i) {
      s->start_pixel_sample(pixel, i);
      Point2 f = s->get_pixel_2d();
      Point2 l = s->get_2d();
      float u = s->get_1d();
      int fs = int(f.x * 4) + 4 * int(f.y * 3), ls = int(l.x * 4) + 4 * int(l.y * 3);
      film.insert(fs);
      lens.insert(ls);
      path_1d.insert(int(u * 12));
      film_order.push_back(fs);
      lens_order.push_back(ls);
    }
    EXPECT_EQ(film.size(), 12u);
    EXPECT_EQ(lens.size(), 12u);
    EXPECT_EQ(path_1d.size(), 12u);
    EXPECT_NE(film_order, lens_order);  // each dimension has its own permutation
  }
}

TEST(Stratified, WithoutJitterSamplesAreStratumCentres) {
  auto s = make_sampler("stratified", {int_param("xsamples", 2), int_param("ysamples", 2),
                                       bool_param("jitter", false)});
  std::multiset<std::pair<float, float>> centres;
  for (int i = 0; i < 4; ++i) {
    s->start_pixel_sample({1, 1}, i);
    Point2 p = s->get_pixel_2d();
    centres.insert({p.x, p.y});
    float u = s->get_1d();
    EXPECT_TRUE(u == 0.125f || u == 0.375f || u == 0.625f || u == 0.875f) << u;
  }
  std::multiset<std::pair<float, float>> expected{
      {0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}};
  EXPECT_EQ(centres, expected);
}

}  // namespace
}  // namespace entropic
