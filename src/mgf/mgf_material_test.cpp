#include "mgf/mgf_material.h"

#include <gtest/gtest.h>

#include <cmath>

namespace entropic {
namespace {

double number(const ParamDict& d, const std::string& name, size_t i = 0) {
  const Parameter* p = d.find(name);
  return p ? p->numbers.at(i) : std::nan("");
}

const MappedMaterial::Part& part(const MappedMaterial& m, const std::string& suffix) {
  for (const auto& p : m.parts)
    if (p.name == "x-" + suffix) return p;
  throw std::runtime_error("no part " + suffix);
}

std::string type_of(const MappedMaterial::Part& p) { return p.params.find("type")->strings.at(0); }

TEST(MgfMaterial, EdIsLuminousExitanceAt183LumensPerWatt) {
  MgfMaterial m;
  m.ed = kPi * 183.07;  // lm/m^2 of a grey Lambertian emitter of radiance 1 W/m^2/sr
  auto light = map_mgf_emission(m, {});
  ASSERT_TRUE(light);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(number(*light, "L", size_t(c)), 1.0, 1e-5);
}

// A window pane: ts .94, rs .04 and nothing else, two-sided. 98% is specular, as a thin slab
// whose reflectance is .04 / .98: one face reflects r = .04 / 1.92 = 1/48, eta =
// (1 + sqrt r) / (1 - sqrt r) = 1.3373704; the other 2% is absorbed (a black diffuse part).
TEST(MgfMaterial, APaneOfGlassIsAThinDielectricMixedWithItsAbsorption) {
  MgfMaterial m;
  m.ts = 0.94, m.rs = 0.04;
  MappedMaterial g = map_mgf_material(m, "x", {});
  EXPECT_EQ(g.type, "mix");
  EXPECT_NEAR(number(g.params, "amount"), 0.98, 1e-12);
  EXPECT_EQ(g.params.find("materials")->strings, (std::vector<std::string>{"x-diffuse", "x-specular"}));
  EXPECT_EQ(type_of(part(g, "specular")), "thindielectric");
  EXPECT_NEAR(number(part(g, "specular").params, "eta"), 1.3373704, 1e-6);
  EXPECT_EQ(type_of(part(g, "diffuse")), "diffuse");
  EXPECT_EQ(number(part(g, "diffuse").params, "reflectance"), 0);
  EXPECT_TRUE(g.notes.empty());
  EXPECT_NEAR(thin_dielectric_eta(0), 1, 1e-12);
}

// rd .16 with ts .5: half the light goes straight through, the other half holds all of rd.
TEST(MgfMaterial, ATranslucentFaceKeepsItsDiffuseReflection) {
  MgfMaterial m;
  m.rd = 0.16, m.ts = 0.5;
  MappedMaterial g = map_mgf_material(m, "x", {});
  EXPECT_EQ(g.type, "mix");
  EXPECT_NEAR(number(g.params, "amount"), 0.5, 1e-12);
  EXPECT_NEAR(number(part(g, "specular").params, "eta"), 1, 1e-12);  // no reflection
  EXPECT_NEAR(number(part(g, "diffuse").params, "reflectance", 1), 0.32, 1e-6);
}

TEST(MgfMaterial, DiffuseTransmissionAndSpecularAloneNeedNoMix) {
  MgfMaterial m;
  m.rd = 0.3, m.td = 0.4;
  MappedMaterial d = map_mgf_material(m, "x", {});
  EXPECT_EQ(d.type, "diffusetransmission");
  EXPECT_NEAR(number(d.params, "reflectance", 1), 0.3, 1e-6);
  EXPECT_NEAR(number(d.params, "transmittance", 1), 0.4, 1e-6);
  EXPECT_TRUE(d.parts.empty());
  MgfMaterial s;
  s.ts = 0.92, s.rs = 0.08;  // lossless: the slab alone
  MappedMaterial t = map_mgf_material(s, "x", {});
  EXPECT_EQ(t.type, "thindielectric");
  EXPECT_NEAR(number(t.params, "eta"), thin_dielectric_eta(0.08), 1e-12);
}

TEST(MgfMaterial, OneSidedWithAnIndexIsADielectricInterface) {
  MgfMaterial m;
  m.ts = 0.9, m.sides = 1, m.nr = 1.5;
  MappedMaterial d = map_mgf_material(m, "x", {});
  EXPECT_EQ(d.type, "dielectric");
  EXPECT_EQ(number(d.params, "eta"), 1.5);
  EXPECT_EQ(d.notes.size(), 1u);
}

// sRGB's red primary at Y = .8 needs R = .8 / .2126: scaled down to 1, with a note.
TEST(MgfMaterial, ColoursOutsideTheGamutStayBelowOne) {
  MgfMaterial m;
  m.rd = 0.8, m.rd_color = mgf_color_from_xy(0.64, 0.33);
  MappedMaterial d = map_mgf_material(m, "x", {});
  EXPECT_EQ(d.type, "diffuse");
  EXPECT_NEAR(number(d.params, "reflectance", 0), 1, 1e-6);
  EXPECT_LT(number(d.params, "reflectance", 1), 0.05);
  EXPECT_TRUE(d.notes.empty());  // the reader warns once for the whole scene
  EXPECT_TRUE(d.out_of_gamut);
}

// A green-tinted pane: the slab's lobes carry the ts and rs colours with their largest
// channel at 1 (a luminance-1 tint would need a channel above 1); a grey pane has no tint (a
// plain pbrt-v4 material).
TEST(MgfMaterial, ATintedPaneKeepsItsColours) {
  MgfMaterial m;
  m.ts = 0.9, m.rs = 0.1;
  m.ts_color = mgf_color_from_xy(0.31, 0.36), m.rs_color = mgf_color_from_xy(0.31, 0.31);
  MappedMaterial g = map_mgf_material(m, "x", {});
  EXPECT_EQ(g.type, "thindielectric");
  EXPECT_FALSE(g.out_of_gamut);
  RGB green = mgf_color_to_rgb(m.ts_color, 1), blue = mgf_color_to_rgb(m.rs_color, 1);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(number(g.params, "transmittance", size_t(c)), green[c] / green.g, 1e-6);
    EXPECT_NEAR(number(g.params, "reflectance", size_t(c)), blue[c] / blue.b, 1e-6);
  }
  EXPECT_LT(number(g.params, "transmittance", 0), 0.95);  // visibly tinted
  EXPECT_LT(number(g.params, "reflectance", 1), 0.95);
  m.ts_color = m.rs_color = MgfColor{};
  MappedMaterial grey = map_mgf_material(m, "x", {});
  EXPECT_EQ(grey.params.find("transmittance"), nullptr);
  EXPECT_EQ(grey.params.find("reflectance"), nullptr);
}

TEST(MgfMaterial, MoreThanEverythingIsScaledDown) {
  MgfMaterial m;
  m.rd = 0.6, m.ts = 0.6;  // 1.2: rd .5, ts .5
  MappedMaterial g = map_mgf_material(m, "x", {});
  EXPECT_NEAR(number(g.params, "amount"), 0.5, 1e-12);
  EXPECT_NEAR(number(part(g, "diffuse").params, "reflectance", 1), 1, 1e-6);
  EXPECT_EQ(g.notes.size(), 1u);
}

}  // namespace
}  // namespace entropic
