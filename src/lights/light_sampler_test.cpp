#include <gtest/gtest.h>

#include "lights/light_sampler.h"
#include "lights/test_support.h"

namespace entropic {
namespace {

std::shared_ptr<Light> point_light(float intensity) {
  ParamDict dict({number_param(ParamType::RGB, "I", {intensity, intensity, intensity})});
  return light_registry().create("point", dict, LightContext{}, {});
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

TEST(LightSampler, BvhFallsBackToPowerAndUnknownNamesThrow) {
  std::vector<std::shared_ptr<Light>> lights = {point_light(1), point_light(3)};
  EXPECT_NEAR(make_light_sampler("bvh", lights)->pmf(lights[1].get()), 0.75, 1e-6);
  EXPECT_THROW(make_light_sampler("exhaustive", lights), std::invalid_argument);
  EXPECT_FALSE(make_light_sampler("power", {})->sample(0.5f));
}

}  // namespace
}  // namespace entropic
