// The BVH light sampler on scenes/many-lights (100 small area lights, point and spot lights
// and a sky over a floor): it renders the image the power sampler renders, within noise, with
// far less noise at equal samples, and the same bits on 1 and 2 threads.
#include <gtest/gtest.h>
#include <tbb/global_control.h>


#include "agree_within_noise.h"
#include "render_helpers.h"

namespace entropic::test {
namespace {

const std::string kScene = std::string(ENTROPIC_SOURCE_DIR) + "/scenes/many-lights/scene.pbrt";

Image render(const std::string& light_sampler, int seed, int threads = 2) {
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, size_t(threads));
  SceneDescription d = read_file_at(kScene, 32, 32, 16);
  d.integrator.params.set_string("lightsampler", light_sampler);
  d.filter.name = "box";
  d.sampler.params.set_int("seed", seed);
  return render_description(d);
}

// A pixel's variance, averaged over the image and channels, from two renders' difference.
double pixel_variance(const Renders& r) {
  double v = 0;
  for (int y = 0; y < r.a.height(); ++y)
    for (int x = 0; x < r.a.width(); ++x)
      for (int c = 0; c < 3; ++c) v += sqr(double(r.a.at(x, y, c)) - r.b.at(x, y, c)) / 2;
  return v / (3.0 * r.a.width() * r.a.height());
}

TEST(ManyLights, BvhAgreesWithPowerWithinNoiseAndIsLessNoisy) {
  Renders bvh{render("bvh", 1), render("bvh", 2)};
  Renders power{render("power", 1), render("power", 2)};
  expect_agree_within_noise(bvh, power, 16);
  double v_bvh = pixel_variance(bvh), v_power = pixel_variance(power);
  // Measured: the power sampler's pixel variance is 3.0 times the BVH's (0.096 and 0.031).
  EXPECT_LT(v_bvh * 2, v_power) << "bvh " << v_bvh << ", power " << v_power;
}

TEST(ManyLights, OneAndTwoThreadsGiveBitwiseIdenticalImages) {
  EXPECT_TRUE(images_identical(render("bvh", 0, 1), render("bvh", 0, 2)));
}

}  // namespace
}  // namespace entropic::test
