// Albedos for radiosity and --diffuse-only scenes.
#include "materials/albedo.h"

#include <gtest/gtest.h>

#include "core/test_params.h"

namespace entropic {
namespace {

std::shared_ptr<const Material> make(const std::string& name, std::vector<Parameter> params) {
  return material_registry().create(name, ParamDict(std::move(params), test_loc(1)),
                                    MaterialContext{}, test_loc(1));
}

Parameter rgb_param(const std::string& name, float r, float g, float b) {
  return number_param(ParamType::RGB, name, {r, g, b});
}

SurfaceInteraction up() {
  SurfaceInteraction si;
  si.n = si.ns = Normal3(0, 0, 1);
  si.dpdu = Vec3(1, 0, 0);
  si.wo = si.n;
  return si;
}

// One sample weighs f cos / pdf = (R / pi) cos / (cos / pi): R up to rounding.
TEST(Albedo, DiffuseIsItsReflectance) {
  auto m = make("diffuse", {rgb_param("reflectance", 0.25f, 0.5f, 0.75f)});
  ScratchBuffer scratch;
  RGB a = hemispherical_albedo(*m, up(), up().n, scratch);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], 0.25f * (c + 1), 1e-6f);
  EXPECT_EQ(diffuse_version(m), m);  // unchanged, textures and all
}

// A mix of two diffuse materials reflects their average.
TEST(Albedo, MixAveragesItsMaterials) {
  auto a = make("diffuse", {rgb_param("reflectance", 0.2f, 0.2f, 0.2f)});
  auto b = make("diffuse", {rgb_param("reflectance", 0.6f, 0.6f, 0.6f)});
  MaterialContext ctx;
  ctx.named_material = [&](const std::string& name, const FileLoc&) { return name == "a" ? a : b; };
  Parameter names{ParamType::String, "materials", {}, {"a", "b"}, {}, test_loc(1)};
  auto mix = material_registry().create("mix", ParamDict({names}, test_loc(1)), ctx, test_loc(1));
  ScratchBuffer scratch;
  EXPECT_NEAR(hemispherical_albedo(*mix, up(), up().n, scratch).r, 0.4f, 1e-6f);
}

// Radiosity is reflection only: transmitted light counts as absorbed. A pane reflects its slab
// reflectance 2r / (1 + r) = 0.0769 for eta 1.5, diffuse transmission its reflectance; each
// within the 64 strata's resolution of the lobe choice.
TEST(Albedo, TransmissionCountsAsAbsorbed) {
  ScratchBuffer scratch;
  auto pane = make("thindielectric", {number_param(ParamType::Float, "eta", {1.5})});
  EXPECT_NEAR(hemispherical_albedo(*pane, up(), up().n, scratch).g, 0.08f / 1.04f, 1.0f / 64);
  auto paper = make("diffusetransmission", {rgb_param("reflectance", 0.3f, 0.3f, 0.3f),
                                            rgb_param("transmittance", 0.4f, 0.4f, 0.4f)});
  EXPECT_NEAR(hemispherical_albedo(*paper, up(), up().n, scratch).g, 0.3f, 0.7f / 64);
}

// A smooth conductor reflects F(0) at normal incidence, all into the mirror direction: its
// albedo is Schlick/Fresnel's normal reflectance, here ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
TEST(Albedo, SmoothConductorIsItsNormalReflectance) {
  float eta = 0.2f, k = 3.0f;
  auto m = make("conductor", {rgb_param("eta", eta, eta, eta), rgb_param("k", k, k, k)});
  ScratchBuffer scratch;
  float f0 = ((eta - 1) * (eta - 1) + k * k) / ((eta + 1) * (eta + 1) + k * k);
  EXPECT_NEAR(hemispherical_albedo(*m, up(), up().n, scratch).g, f0, 1e-4f);
  std::shared_ptr<const Material> d = diffuse_version(m);
  ASSERT_NE(d, m);
  BSDF bsdf = d->bsdf(up(), 0.5f, scratch);
  EXPECT_TRUE(is_purely_diffuse(bsdf.flags()));
  // A Lambertian f is albedo / pi.
  EXPECT_NEAR(bsdf.f(up().n, normalize(Vec3(0.3f, 0.1f, 1))).g, f0 * kInvPi, 1e-5f);
}

}  // namespace
}  // namespace entropic
