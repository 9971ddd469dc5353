#include <gtest/gtest.h>

#include <boost/math/special_functions/gamma.hpp>

#include "core/rng.h"
#include "lights/bvh_light_sampler.h"
#include "lights/light_sampler.h"
#include "lights/test_support.h"
#include "shapes/shape.h"
#include "shapes/shape_test_util.h"

namespace entropic {
namespace {

std::shared_ptr<Light> make_light(const std::string& name, std::vector<Parameter> params) {
  ParamDict dict(std::move(params));
  return light_registry().create(name, dict, LightContext{}, {});
}

std::shared_ptr<Light> point_light(float intensity, const Point3& at = {0, 0, 0}) {
  return make_light("point", {number_param(ParamType::RGB, "I", {intensity, intensity, intensity}),
                              number_param(ParamType::Point3, "from", {at.x, at.y, at.z})});
}

// A one-sided triangle light of radiance L (its normal follows the winding a, b, c).
std::shared_ptr<Light> triangle_light(const Point3& a, const Point3& b, const Point3& c, float L,
                                      bool two_sided = false) {
  auto g = test::make_shape("trianglemesh", {number_param(ParamType::Point3, "P",
                                                          {a.x, a.y, a.z, b.x, b.y, b.z, c.x,
                                                           c.y, c.z})});
  ParamDict dict({number_param(ParamType::RGB, "L", {L, L, L}), bool_param("twosided", two_sided)});
  return area_light_registry().create("diffuse", dict,
                                      AreaLightContext{g, 0, {}, "", nullptr, g->total_area()}, {});
}

std::shared_ptr<Light> spot_light(const Point3& from, const Point3& to, float cone, float I) {
  return make_light("spot", {number_param(ParamType::Point3, "from", {from.x, from.y, from.z}),
                             number_param(ParamType::Point3, "to", {to.x, to.y, to.z}),
                             float_param("coneangle", cone),
                             number_param(ParamType::RGB, "I", {I, I, I})});
}

Vec3 random_direction(PCG32& rng) {
  float z = 1 - 2 * rng.uniform(), phi = 2 * kPi * rng.uniform();
  float r = safe_sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}
Point3 random_point(PCG32& rng, float extent) {
  return Point3(rng.uniform(), rng.uniform(), rng.uniform()) * (2 * extent) -
         Vec3(extent, extent, extent);
}

// Forty triangle lights facing every way (some two-sided) of radiances over two decades,
// point and spot lights, and two lights at infinity: the mix the BVH sampler has to weigh.
std::vector<std::shared_ptr<Light>> mixed_lights() {
  PCG32 rng(7, 11);
  std::vector<std::shared_ptr<Light>> lights;
  for (int i = 0; i < 40; ++i) {
    Point3 c = random_point(rng, 5);
    float size = 0.05f + rng.uniform() * 0.5f;
    Point3 a = c + random_direction(rng) * size, b = c + random_direction(rng) * size,
           d = c + random_direction(rng) * size;
    lights.push_back(triangle_light(a, b, d, 0.5f + 50 * sqr(rng.uniform()), i % 7 == 0));
  }
  for (int i = 0; i < 8; ++i) lights.push_back(point_light(0.1f + i, random_point(rng, 5)));
  for (int i = 0; i < 4; ++i)
    lights.push_back(
        spot_light(random_point(rng, 5), random_point(rng, 5), 10 + 20.0f * i, 3 + 2.0f * i));
  lights.push_back(make_light("distant", {number_param(ParamType::RGB, "L", {1, 1, 1})}));
  lights.push_back(make_light("infinite", {number_param(ParamType::RGB, "L", {0.2, 0.2, 0.2})}));
  Bounds3 scene;
  scene.expand(Point3(-6, -6, -6));
  scene.expand(Point3(6, 6, 6));
  for (auto& l : lights) l->preprocess(scene);
  return lights;
}

// Points to light: in the middle of the lights, with a surface normal or in a medium.
std::vector<LightSampleContext> random_contexts(int count) {
  PCG32 rng(5, 3);
  std::vector<LightSampleContext> contexts;
  for (int i = 0; i < count; ++i) {
    Normal3 n = i % 4 == 3 ? Normal3(0, 0, 0) : random_direction(rng);
    contexts.push_back({random_point(rng, 6), n, n});
  }
  return contexts;
}

// Stratified u over [0,1): the frequencies equal the alias table's probabilities up to 1/n.
std::map<const Light*, double> frequencies(const LightSampler& sampler, int n) {
  std::map<const Light*, double> f;
  for (int i = 0; i < n; ++i) {
    auto s = sampler.sample((i + 0.5f) / n);
    EXPECT_TRUE(s);
    EXPECT_EQ(s->pmf, sampler.pmf(s->light));
    f[s->light] += 1.0 / n;
  }
  return f;
}

TEST(LightSampler, PowerPmfIsProportionalToPower) {
  std::vector<std::shared_ptr<Light>> lights = {point_light(1), point_light(2), point_light(0),
                                                point_light(5), point_light(0.5f)};
  auto sampler = make_light_sampler("power", lights);
  double total = 8.5;
  std::vector<double> expected = {1 / total, 2 / total, 0, 5 / total, 0.5 / total};
  auto f = frequencies(*sampler, 100000);
  EXPECT_EQ(f.count(lights[2].get()), 0u);  // zero power is never chosen
  for (size_t i = 0; i < lights.size(); ++i) {
    EXPECT_NEAR(sampler->pmf(lights[i].get()), expected[i], 1e-6) << i;
    EXPECT_NEAR(f[lights[i].get()], expected[i], 1e-4) << i;
    // The context changes nothing.
    EXPECT_EQ(sampler->pmf(LightSampleContext{{3, 0, 0}, {1, 0, 0}, {1, 0, 0}}, lights[i].get()),
              sampler->pmf(lights[i].get()));
  }
  EXPECT_EQ(sampler->pmf(nullptr), 0);
}

TEST(LightSampler, UniformAndAllZeroPowerChooseEveryLightEqually) {
  std::vector<std::shared_ptr<Light>> lights = {point_light(1), point_light(7), point_light(3)};
  auto uniform = make_light_sampler("uniform", lights);
  std::vector<std::shared_ptr<Light>> dark = {point_light(0), point_light(0)};
  auto zero = make_light_sampler("power", dark);
  auto f = frequencies(*uniform, 30000);
  for (const auto& l : lights) {
    EXPECT_NEAR(uniform->pmf(l.get()), 1 / 3.0, 1e-6);
    EXPECT_NEAR(f[l.get()], 1 / 3.0, 1e-4);
  }
  for (const auto& l : dark) EXPECT_NEAR(zero->pmf(l.get()), 0.5, 1e-6);
}

TEST(LightSampler, UnknownNamesThrowAndListTheValidOnes) {
  std::vector<std::shared_ptr<Light>> lights = {point_light(1), point_light(3)};
  try {
    make_light_sampler("exhaustive", lights);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown light sampler 'exhaustive'; valid: uniform, power, bvh");
  }
  EXPECT_FALSE(make_light_sampler("power", {})->sample(0.5f));
  EXPECT_FALSE(make_light_sampler("bvh", {})->sample(LightSampleContext{}, 0.5f));
}

// At every point the BVH's pmf sums over the lights to the probability that sample() finds
// a light (below one where a group's bounds admit light that none of its lights sends),
// sample() reports the pmf that pmf() gives, and 20,000 samples follow it (Pearson's
// chi-square over the lights and "none", cells pooled to expect >= 5).
TEST(BvhLightSampler, PmfSumsToOneAndSamplesFollowIt) {
  auto lights = mixed_lights();
  BvhLightSampler bvh(lights);
  EXPECT_EQ(bvh.node_count(), 2 * 52u - 1);  // a binary tree over the finite lights
  PCG32 rng(1, 2);
  double least_sum = 1;
  for (const LightSampleContext& ctx : random_contexts(12)) {
    std::map<const Light*, int> index;
    std::vector<double> pmf;
    double sum = 0;
    for (const auto& l : lights) {
      index[l.get()] = int(pmf.size());
      pmf.push_back(bvh.pmf(ctx, l.get()));
      sum += pmf.back();
    }
    EXPECT_LE(sum, 1 + 1e-5);
    least_sum = std::min(least_sum, sum);
    pmf.push_back(std::max(0.0, 1 - sum));  // no light
    const int n = 20000;
    std::vector<double> observed(pmf.size(), 0);
    for (int i = 0; i < n; ++i) {
      auto s = bvh.sample(ctx, rng.uniform());
      if (!s) {
        observed.back() += 1;
        continue;
      }
      EXPECT_NEAR(s->pmf, pmf[index[s->light]], 1e-6 * pmf[index[s->light]]);
      observed[index[s->light]] += 1;
    }
    std::vector<int> order(pmf.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return pmf[a] < pmf[b]; });
    double chi2 = 0, pool_e = 0, pool_o = 0;
    int cells = 0;
    for (int i : order) {
      if (pmf[i] < 1e-6) {
        EXPECT_EQ(observed[i], 0) << "a light of pmf 0 was chosen";
        continue;
      }
      pool_e += pmf[i] * n;
      pool_o += observed[i];
      if (pool_e >= 5) {
        chi2 += sqr(pool_o - pool_e) / pool_e;
        pool_e = pool_o = 0;
        ++cells;
      }
    }
    ASSERT_GT(cells, 5);
    EXPECT_GT(boost::math::gamma_q((cells - 1) / 2.0, chi2 / 2), 1e-4);
  }
  EXPECT_GT(least_sum, 0.9);  // the bounds are tight enough to waste few samples
}

// A light whose pmf is 0 at a point sends it nothing: pmf 0 is only for lights facing away
// (one-sided emitters behind the point, spot lights pointing elsewhere).
TEST(BvhLightSampler, LightsOfPmfZeroSendNothing) {
  auto lights = mixed_lights();
  BvhLightSampler bvh(lights);
  PCG32 rng(9, 9);
  int zero = 0;
  for (const LightSampleContext& ctx : random_contexts(60))
    for (const auto& l : lights) {
      if (bvh.pmf(ctx, l.get()) > 0) continue;
      ++zero;
      for (int i = 0; i < 64; ++i) {
        auto ls = l->sample_li(ctx, Point2(rng.uniform(), rng.uniform()));
        EXPECT_TRUE(!ls || ls->L.is_black());
      }
    }
  EXPECT_GT(zero, 200);  // the test saw many such lights
}

// A one-sided square light facing +z and a spot light along +x: behind them (below the
// square, beyond its bounding sphere; behind the spot) their pmf is 0 and they are never
// chosen; in front they are.
TEST(BvhLightSampler, NothingBehindOneSidedEmitters) {
  std::vector<std::shared_ptr<Light>> lights = {
      triangle_light({-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, 5),
      triangle_light({-1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, 5),
      spot_light({0, 0, 0}, {1, 0, 0}, 30, 10), point_light(0.01f, {0, 0, -3})};
  BvhLightSampler bvh(lights);
  LightSampleContext below{{0.2f, 0.1f, -2}, {0, 0, 1}, {0, 0, 1}};
  LightSampleContext behind_spot{{-4, 0.5f, 2}, {0, 0, 1}, {0, 0, 1}};
  LightSampleContext above{{0.2f, 0.1f, 2}, {0, 0, -1}, {0, 0, -1}};
  EXPECT_EQ(bvh.pmf(below, lights[0].get()), 0);
  EXPECT_EQ(bvh.pmf(below, lights[1].get()), 0);
  EXPECT_EQ(bvh.pmf(behind_spot, lights[2].get()), 0);
  EXPECT_GT(bvh.pmf(above, lights[0].get()), 0.1f);
  EXPECT_GT(bvh.pmf(LightSampleContext{{5, 0.5f, 0}, {}, {}}, lights[2].get()), 0.5f);
  for (int i = 0; i < 10000; ++i) {
    float u = (i + 0.5f) / 10000;
    auto s = bvh.sample(below, u);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->light == lights[2].get() || s->light == lights[3].get());
    auto t = bvh.sample(behind_spot, u);
    ASSERT_TRUE(t);
    EXPECT_NE(t->light, lights[2].get());
  }
}

// Without a point to light the BVH sampler chooses by power, as "power" does.
TEST(BvhLightSampler, WithoutAPointChoosesByPower) {
  auto lights = mixed_lights();
  auto power = make_light_sampler("power", lights);
  BvhLightSampler bvh(lights);
  for (const auto& l : lights) EXPECT_EQ(bvh.pmf(l.get()), power->pmf(l.get()));
}

// Lights at infinity share 1 - 1 / (their number + 1) uniformly; with no other lights, all.
TEST(BvhLightSampler, LightsAtInfinityAreChosenApart) {
  auto sky = make_light("infinite", {number_param(ParamType::RGB, "L", {1, 1, 1})});
  auto sun = make_light("distant", {number_param(ParamType::RGB, "L", {9, 9, 9})});
  auto lamp = point_light(1, {0, 0, 1});
  LightSampleContext ctx{{0, 0, 0}, {0, 0, 1}, {0, 0, 1}};
  BvhLightSampler mixed({sky, sun, lamp});
  EXPECT_FLOAT_EQ(mixed.pmf(ctx, sky.get()), 1 / 3.0f);
  EXPECT_FLOAT_EQ(mixed.pmf(ctx, sun.get()), 1 / 3.0f);
  EXPECT_FLOAT_EQ(mixed.pmf(ctx, lamp.get()), 1 / 3.0f);
  BvhLightSampler skies({sky, sun});
  EXPECT_FLOAT_EQ(skies.pmf(ctx, sky.get()), 0.5f);
  EXPECT_EQ(skies.sample(ctx, 0.7f)->light, sun.get());
}

// The importance of a point light is its intensity over the squared distance, times the
// cosine at the lit point: pmfs of two lights follow their irradiances.
TEST(BvhLightSampler, TwoPointLightsByIrradiance) {
  auto near = point_light(1, {0, 0, 1}), far = point_light(8, {0, 3, 4});  // 1 and 8/25 * 4/5
  BvhLightSampler bvh({near, far});
  LightSampleContext ctx{{0, 0, 0}, {0, 0, 1}, {0, 0, 1}};
  float e_near = 1, e_far = 8.0f / 25 * 0.8f;
  EXPECT_NEAR(bvh.pmf(ctx, near.get()), e_near / (e_near + e_far), 1e-5);
  EXPECT_NEAR(bvh.pmf(ctx, far.get()), e_far / (e_near + e_far), 1e-5);
}

}  // namespace
}  // namespace entropic
