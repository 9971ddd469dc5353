// The "subsurface" material: the dipole's diffuse reflectance against values computed by hand
// from its formula, its inversion, and the coefficients each way of giving them puts into the
// interior medium.
#include <gtest/gtest.h>

#include "core/test_params.h"
#include "materials/material.h"
#include "media/medium.h"
#include "media/subsurface_albedo.h"

namespace entropic {
namespace {

// Fdr = -1.440 / eta^2 + 0.710 / eta + 0.668 + 0.0636 eta: at eta = 1 the terms nearly cancel
// (-1.44 + 0.71 + 0.668 + 0.0636 = 0.0016); at water's 1.33, 0.4723573.
TEST(Subsurface, DiffuseFresnelReflectance) {
  EXPECT_NEAR(diffuse_fresnel_reflectance(1), 0.0016, 1e-12);
  EXPECT_NEAR(diffuse_fresnel_reflectance(1.33), 0.4723573481824863, 1e-12);
}

// Rd(a') = a'/2 (1 + exp(-4/3 A sqrt(3 (1 - a')))) exp(-sqrt(3 (1 - a'))), A = (1 + Fdr) /
// (1 - Fdr). At eta = 1, a' = 0.5: sqrt(1.5) = 1.2247449, A = 1.0032051, so
// Rd = 0.25 (1 + exp(-1.6382268)) exp(-1.2247449) = 0.0877329. The rest by the same formula.
TEST(Subsurface, DipoleDiffuseReflectance) {
  const double albedo[3] = {0.5, 0.9, 0.99};
  const double at_1[3] = {0.08773286671902476, 0.3852911268263887, 0.7464691054215045};
  const double at_133[3] = {0.0742291691701536, 0.2941281134997059, 0.6348085935587409};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(dipole_diffuse_reflectance(albedo[i], 1), at_1[i], 1e-12) << albedo[i];
    EXPECT_NEAR(dipole_diffuse_reflectance(albedo[i], 1.33), at_133[i], 1e-12) << albedo[i];
  }
  // No scattering reflects nothing; no absorption reflects everything, whatever the boundary.
  for (double eta : {1.0, 1.33, 1.5}) {
    EXPECT_EQ(dipole_diffuse_reflectance(0, eta), 0);
    EXPECT_EQ(dipole_diffuse_reflectance(1, eta), 1);
  }
}

TEST(Subsurface, InversionRoundTrips) {
  for (double eta : {1.0, 1.33, 1.5})
    for (double a : {0.0, 0.1, 0.5, 0.9, 0.99, 0.999, 1.0})
      EXPECT_NEAR(invert_dipole_reflectance(dipole_diffuse_reflectance(a, eta), eta), a, 1e-9)
          << "eta " << eta << ", albedo " << a;
  EXPECT_NEAR(invert_dipole_reflectance(0.0877329, 1), 0.5, 1e-6);  // the hand-computed value
  EXPECT_EQ(invert_dipole_reflectance(-0.5, 1.33), 0);  // reflectances clamp to [0, 1]
  EXPECT_EQ(invert_dipole_reflectance(1.5, 1.33), 1);
}

// Reflectances whose reduced albedos are 0.5, 0.9 and 0.99 at eta = 1.33, with mean free
// paths 1, 2 and 4: sigma_t = 1 / mfp, sigma_s = a sigma_t, sigma_a = (1 - a) sigma_t. With
// g = 0.5 the reduced albedo 0.5 is the single-scattering albedo 0.5 / (1 - 0.5 + 0.25) = 2/3.
TEST(Subsurface, CoefficientsFromReflectanceAndMeanFreePath) {
  RGB r(0.0742291691701536f, 0.2941281134997059f, 0.6348085935587409f);
  Coefficients c = coefficients_from_reflectance(r, RGB(1, 2, 4), 1.33f, 0);
  const float sigma_s[3] = {0.5f, 0.45f, 0.2475f}, sigma_a[3] = {0.5f, 0.05f, 0.0025f};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.sigma_s[i], sigma_s[i], 1e-5f) << i;
    EXPECT_NEAR(c.sigma_a[i], sigma_a[i], 1e-5f) << i;
  }
  Coefficients forward = coefficients_from_reflectance(r, RGB(1), 1.33f, 0.5f);
  EXPECT_NEAR(forward.sigma_s.r, 2.0f / 3, 1e-5f);
  EXPECT_NEAR(forward.sigma_a.r, 1.0f / 3, 1e-5f);
  EXPECT_EQ(forward.g, 0.5f);
}

std::shared_ptr<const Material> subsurface(std::vector<Parameter> params) {
  return material_registry().create("subsurface", ParamDict(std::move(params), test_loc(1)),
                                    MaterialContext{}, test_loc(1));
}

Parameter rgb_param(const std::string& name, std::vector<double> v, int line = 1) {
  return number_param(ParamType::RGB, name, std::move(v), line);
}

void expect_interior(const Material& m, const RGB& sigma_a, const RGB& sigma_s) {
  ASSERT_TRUE(m.interior());
  MediumProperties mp = m.interior()->at(Point3(0.3f, -2, 5));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(mp.sigma_a[c], sigma_a[c], 1e-6f * sigma_a[c] + 1e-6f) << c;
    EXPECT_NEAR(mp.sigma_s[c], sigma_s[c], 1e-6f * sigma_s[c] + 1e-6f) << c;
  }
  EXPECT_TRUE(mp.Le.is_black());
}

// The four ways, in pbrt-v4's order: a measured medium by name (Jensen et al.'s Skin1:
// sigma_s' = (0.74, 0.88, 1.01), sigma_a = (0.032, 0.17, 0.48) per mm, here per cm), the
// coefficients, a reflectance, and nothing (whole milk).
TEST(Subsurface, EachWayOfGivingTheCoefficientsReachesTheInterior) {
  auto skin = subsurface({string_param("name", "Skin1"), float_param("scale", 10)});
  expect_interior(*skin, RGB(0.32f, 1.7f, 4.8f), RGB(7.4f, 8.8f, 10.1f));
  EXPECT_FLOAT_EQ(skin->interior()->phase().p(Vec3(0, 0, 1), Vec3(0, 0, 1)),
                  skin->interior()->phase().p(Vec3(0, 0, 1), Vec3(0, 0, -1)));  // g = 0
  expect_interior(*subsurface({rgb_param("sigma_a", {0.1, 0.2, 0.3}),
                               rgb_param("sigma_s", {1, 2, 3}), float_param("scale", 2)}),
                  RGB(0.2f, 0.4f, 0.6f), RGB(2, 4, 6));
  // Reduced albedos 0.5, 0.9, 0.99 under the default eta 1.33, mfp 1 times scale 0.5.
  expect_interior(*subsurface({rgb_param("reflectance", {0.0742291691701536, 0.2941281134997059,
                                                         0.6348085935587409}),
                               float_param("scale", 0.5)}),
                  RGB(1, 0.2f, 0.02f), RGB(1, 1.8f, 1.98f));
  expect_interior(*subsurface({}), RGB(0.0011f, 0.0024f, 0.014f), RGB(2.55f, 3.21f, 3.77f));
}

// As in pbrt-v4, the measured media's reduced coefficients take g = 0: a "g" with a name is
// ignored, with a warning.
TEST(Subsurface, NamedMediaIgnoreGWithAWarning) {
  ::testing::internal::CaptureStderr();
  auto marble = subsurface({string_param("name", "Marble"), float_param("g", 0.8f, 2)});
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "s.pbrt:2:5: warning: \"g\" is ignored with a named medium: its coefficients are "
            "reduced scattering coefficients, for g = 0\n");
  const HenyeyGreenstein& phase = marble->interior()->phase();
  EXPECT_FLOAT_EQ(phase.p(Vec3(0, 0, 1), Vec3(0, 0, 1)), phase.p(Vec3(0, 0, 1), Vec3(0, 0, -1)));
}

std::string error_of(std::vector<Parameter> params) {
  try {
    subsurface(std::move(params));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Subsurface, ConflictingOrInvalidCoefficientsAreErrors) {
  EXPECT_EQ(error_of({rgb_param("sigma_a", {1, 1, 1}, 2)}),
            "s.pbrt:2:5: error: subsurface takes \"sigma_a\" and \"sigma_s\" together, not only "
            "\"sigma_a\"");
  EXPECT_EQ(error_of({string_param("name", "Marble"), rgb_param("reflectance", {1, 1, 1}, 3)}),
            "s.pbrt:3:5: error: subsurface takes \"name\" or \"reflectance\", not both");
  EXPECT_EQ(error_of({rgb_param("sigma_a", {1, 1, 1}), rgb_param("sigma_s", {1, 1, 1}),
                      rgb_param("mfp", {1, 1, 1}, 4)}),
            "s.pbrt:4:5: error: subsurface takes \"sigma_a\" or \"mfp\", not both");
  EXPECT_EQ(error_of({rgb_param("mfp", {1, 1, 1}, 2)}),
            "s.pbrt:2:5: error: subsurface's \"mfp\" goes with \"reflectance\", which is not "
            "given");
  EXPECT_EQ(error_of({rgb_param("sigma_a", {1, -1, 1}, 2), rgb_param("sigma_s", {1, 1, 1})}),
            "s.pbrt:2:5: error: subsurface's \"sigma_a\" must not be negative");
  EXPECT_EQ(error_of({rgb_param("reflectance", {0.5, 0.5, 0.5}), rgb_param("mfp", {1, 0, 1}, 3)}),
            "s.pbrt:3:5: error: subsurface's \"mfp\" must be positive");
  EXPECT_EQ(error_of({float_param("scale", 0, 2)}),
            "s.pbrt:2:5: error: subsurface's \"scale\" must be positive");
  EXPECT_EQ(error_of({float_param("g", 1, 2)}), "s.pbrt:2:5: error: 'g' must lie in (-1, 1)");
  EXPECT_NE(error_of({string_param("name", "Skin3", 2)})
                .find("s.pbrt:2:5: error: unknown measured medium 'Skin3'; available: Apple, "),
            std::string::npos);
}

}  // namespace
}  // namespace entropic
