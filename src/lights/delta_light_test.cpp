#include <gtest/gtest.h>

#include "core/color.h"
#include "lights/light.h"
#include "lights/test_support.h"

namespace entropic {
namespace {

std::shared_ptr<Light> make_light(const std::string& name, std::vector<Parameter> params,
                                  const Transform& light_to_world = Transform()) {
  ParamDict dict(std::move(params));
  return light_registry().create(name, dict, LightContext{light_to_world, ""}, {});
}

void expect_rgb_near(const RGB& a, const RGB& b, float rel = 1e-5f) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], rel * std::max(1.0f, std::abs(b[c])));
}

void expect_vec_near(const Vec3& a, const Vec3& b, float tol = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

LightSampleContext at(const Point3& p, const Normal3& n = {}) { return {p, n, n}; }

TEST(PointLight, IrradianceFallsWithTheSquaredDistance) {
  auto light = make_light("point",
                          {number_param(ParamType::RGB, "I", {2, 4, 8}),
                           number_param(ParamType::Float, "scale", {0.5}),
                           number_param(ParamType::Point3, "from", {1, 0, 0})},
                          Transform::translate({0, 1, 0}));
  EXPECT_TRUE(light->is_delta());
  auto ls = light->sample_li(at({1, 1, 3}), {0.3f, 0.7f});
  ASSERT_TRUE(ls);
  expect_rgb_near(ls->L, RGB(1, 2, 4) / 9);  // I / d^2 with d = 3
  expect_vec_near(ls->wi, {0, 0, -1});
  expect_vec_near(ls->p_light, {1, 1, 0});
  EXPECT_EQ(ls->pdf, 1);
  EXPECT_EQ(light->pdf_li(at({1, 1, 3}), ls->wi, nullptr), 0);
  expect_rgb_near(light->phi(), RGB(1, 2, 4) * (4 * kPi));
}

TEST(PointLight, PowerSetsTheEmittedLuminousPower) {
  auto light = make_light("point", {number_param(ParamType::RGB, "I", {1, 2, 3}),
                                    number_param(ParamType::Float, "power", {100})});
  EXPECT_NEAR(light->phi().luminance(), 100, 1e-3);
  // The colour is kept: only its magnitude changes.
  RGB phi = light->phi();
  EXPECT_NEAR(phi.g / phi.r, 2, 1e-5);
}

TEST(PointLight, BlackbodyIsNormalisedToUnitLuminanceAsInPbrt) {
  auto light = make_light("point", {number_param(ParamType::Blackbody, "I", {3000})});
  RGB expected = blackbody_rgb(3000);
  expected = expected / expected.luminance();
  expect_rgb_near(light->phi() / (4 * kPi), expected);
}

TEST(SpotLight, SmoothstepFalloffBetweenConeDeltaAndConeAngle) {
  // Pointing down -z from (0, 0, 1).
  auto light = make_light("spot", {number_param(ParamType::RGB, "I", {4, 4, 4}),
                                   number_param(ParamType::Point3, "from", {0, 0, 1}),
                                   number_param(ParamType::Point3, "to", {0, 0, 0}),
                                   number_param(ParamType::Float, "coneangle", {30}),
                                   number_param(ParamType::Float, "conedelta", {10})});
  auto centre = light->sample_li(at({0, 0, -1}), {});
  ASSERT_TRUE(centre);
  expect_rgb_near(centre->L, RGB(1));  // 4 / 2^2
  expect_vec_near(centre->wi, {0, 0, 1});

  // Inside the full-intensity cone (15 degrees), in the falloff (25), outside (35).
  auto at_angle = [&](float deg) {
    return light->sample_li(at({std::tan(radians(deg)), 0, 0}), {});
  };
  auto inner = at_angle(15);
  ASSERT_TRUE(inner);
  EXPECT_NEAR(inner->L.r, 4 / (1 + sqr(std::tan(radians(15)))), 1e-5);
  auto edge = at_angle(25);
  ASSERT_TRUE(edge);
  float t = (std::cos(radians(25)) - std::cos(radians(30))) /
            (std::cos(radians(20)) - std::cos(radians(30)));
  EXPECT_NEAR(edge->L.r, 4 * t * t * (3 - 2 * t) / (1 + sqr(std::tan(radians(25)))), 1e-5);
  EXPECT_GT(edge->L.r, 0.1f);
  EXPECT_LT(edge->L.r, inner->L.r);
  EXPECT_FALSE(at_angle(35));
}

TEST(SpotLight, PowerAndPhiIntegrateTheFalloff) {
  auto light = make_light("spot", {number_param(ParamType::Float, "power", {10}),
                                   number_param(ParamType::Float, "coneangle", {40}),
                                   number_param(ParamType::Float, "conedelta", {20})});
  EXPECT_NEAR(light->phi().luminance(), 10, 1e-4);
  // Check phi by integrating the intensity over directions: I(theta) on a unit sphere.
  double sum = 0;
  int n = 20000;
  for (int i = 0; i < n; ++i) {
    float cos_theta = -1 + 2 * (i + 0.5f) / n;
    Point3 p(safe_sqrt(1 - sqr(cos_theta)), 0, cos_theta);
    auto ls = light->sample_li(at(p), {});
    if (ls) sum += ls->L.luminance() * 2 * kPi * (2.0 / n);
  }
  EXPECT_NEAR(sum, 10, 1e-2);
}

TEST(SpotLight, RejectsConeDeltaWiderThanTheCone) {
  try {
    make_light("spot", {number_param(ParamType::Float, "conedelta", {40}, 6)});
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "s.pbrt:6:5: error: 'conedelta' must be in [0, coneangle]");
  }
}

TEST(DistantLight, IrradianceFollowsTheCosineLaw) {
  auto light = make_light("distant", {number_param(ParamType::RGB, "L", {1, 2, 3}),
                                      number_param(ParamType::Float, "scale", {2}),
                                      number_param(ParamType::Point3, "from", {0, 0, 1}),
                                      number_param(ParamType::Point3, "to", {0, 0, 0})},
                          Transform::rotate(90, {1, 0, 0}));  // +z turns to -y
  Bounds3 scene;
  scene.expand(Point3(-1, -1, -1));
  scene.expand(Point3(1, 1, 1));
  light->preprocess(scene);
  for (float deg : {0.0f, 30.0f, 60.0f, 89.0f}) {
    Normal3 n(std::sin(radians(deg)), -std::cos(radians(deg)), 0);
    auto ls = light->sample_li(at({0.5f, 0, 0}, n), {});
    ASSERT_TRUE(ls);
    expect_vec_near(ls->wi, {0, -1, 0});
    expect_rgb_near(ls->L * abs_dot(ls->wi, n), RGB(2, 4, 6) * std::cos(radians(deg)));
    EXPECT_GT(distance(ls->p_light, Point3(0, 0, 0)), std::sqrt(3.0f));  // outside the scene
  }
  expect_rgb_near(light->phi(), RGB(2, 4, 6) * (kPi * 3));  // bounding radius sqrt(3)
}

TEST(DistantLight, IlluminanceSetsTheIrradianceOnAFacingSurface) {
  auto light = make_light("distant", {number_param(ParamType::Blackbody, "L", {5000}),
                                      number_param(ParamType::Float, "illuminance", {7})});
  auto ls = light->sample_li(at({0, 0, 0}), {});
  ASSERT_TRUE(ls);
  EXPECT_NEAR(ls->L.luminance(), 7, 1e-4);
  expect_vec_near(ls->wi, {0, 0, -1});  // from - to
}

}  // namespace
}  // namespace entropic
