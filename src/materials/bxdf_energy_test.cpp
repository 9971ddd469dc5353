// Energy and consistency of the BxDFs: albedos against closed forms, energy conservation,
// reciprocity, and agreement between sample_f() and f()/pdf().
#include <gtest/gtest.h>

#include "materials/bxdf_test_util.h"
#include "materials/conductor_bxdf.h"
#include "materials/dielectric_bxdf.h"
#include "materials/diffuse_bxdf.h"
#include "materials/diffuse_transmission_bxdf.h"
#include "materials/fresnel.h"
#include "materials/thin_dielectric_bxdf.h"

namespace entropic {
namespace {

using bxdf_testing::direction_deg;

// The mean of f cos / pdf over n samples and its standard error: an estimate of the albedo.
struct Estimate {
  double mean = 0, error = 0;
};
Estimate sampled_albedo(const BxDF& bxdf, const Vec3& wo, TransportMode mode, int n = 200000) {
  PCG32 rng(7, 11);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    float uc = rng.uniform();
    Point2 u(rng.uniform(), rng.uniform());
    auto s = bxdf.sample_f(wo, uc, u, mode);
    double w = s && s->pdf > 0 ? s->f.g * abs_cos_theta(s->wi) / s->pdf : 0;
    sum += w;
    sum2 += w * w;
  }
  double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

double integrated_albedo(const BxDF& bxdf, const Vec3& wo, TransportMode mode, int cells = 128) {
  return bxdf_testing::integrate_sphere(
      [&](const Vec3& wi) { return double(bxdf.f(wo, wi, mode).g) * abs_cos_theta(wi); },
      cells, cells);
}

TEST(Energy, DiffuseAlbedoIsTheReflectance) {
  DiffuseBxDF bxdf(RGB(0.25f, 0.5f, 0.75f));
  Vec3 wo = direction_deg(40, 10);
  EXPECT_NEAR(integrated_albedo(bxdf, wo, TransportMode::Radiance, 64), 0.5, 1e-4);
  // Cosine sampling is perfect importance sampling: every sample weighs exactly R.
  PCG32 rng(1, 2);
  for (int i = 0; i < 100; ++i) {
    auto s = bxdf.sample_f(wo, rng.uniform(), {rng.uniform(), rng.uniform()},
                           TransportMode::Radiance);
    ASSERT_TRUE(s);
    RGB w = s->f * abs_cos_theta(s->wi) / s->pdf;
    EXPECT_NEAR(w.r, 0.25f, 1e-5f);
    EXPECT_NEAR(w.b, 0.75f, 1e-5f);
  }
  EXPECT_EQ(DiffuseBxDF(RGB(0)).flags(), 0u);
}

TEST(Energy, SmoothConductorReflectsTheFresnelTerm) {
  // A nearly perfect mirror (large k) reflects ~everything at every angle.
  ConductorBxDF mirror(TrowbridgeReitz(0, 0), RGB(1), RGB(1000));
  for (float theta : {0.0f, 60.0f, 85.0f}) {
    auto s = mirror.sample_f(direction_deg(theta, 45), 0.5f, {0.5f, 0.5f},
                             TransportMode::Radiance);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->is_specular());
    EXPECT_NEAR(s->wi.z, std::cos(radians(theta)), 1e-6f);
    EXPECT_NEAR(s->f.r * abs_cos_theta(s->wi) / s->pdf, 1, 1e-4f);
  }
  // Copper-like constants at normal incidence: ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
  ConductorBxDF copper(TrowbridgeReitz(0, 0), RGB(0.2f, 0.92f, 1.1f), RGB(3.9f, 2.45f, 2.14f));
  auto s = copper.sample_f(Vec3(0, 0, 1), 0.5f, {0.5f, 0.5f}, TransportMode::Radiance);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->f.r, (sqr(0.8f) + sqr(3.9f)) / (sqr(1.2f) + sqr(3.9f)), 1e-5f);
  EXPECT_NEAR(s->f.b, (sqr(0.1f) + sqr(2.14f)) / (sqr(2.1f) + sqr(2.14f)), 1e-5f);
  // Specular lobes have no density and no value for arbitrary pairs.
  EXPECT_EQ(copper.pdf(Vec3(0, 0, 1), Vec3(0, 0, 1), TransportMode::Radiance), 0);
  EXPECT_TRUE(copper.f(Vec3(0, 0, 1), Vec3(0, 0, 1), TransportMode::Radiance).is_black());
}

TEST(Energy, SmoothDielectricReflectsAndTransmitsEverything) {
  DielectricBxDF glass(1.5f, TrowbridgeReitz(0, 0));
  for (float theta : {0.0f, 30.0f, 70.0f, 89.0f, 150.0f, 120.0f}) {
    Vec3 wo = direction_deg(theta, 20);
    float fresnel = fresnel_dielectric(wo.z, 1.5f);
    float total = 0;
    // uc below and above the Fresnel reflectance selects each lobe.
    for (float uc : {fresnel * 0.5f, fresnel + (1 - fresnel) * 0.5f}) {
      auto s = glass.sample_f(wo, uc, {0.5f, 0.5f}, TransportMode::Importance);
      if (!s) continue;
      EXPECT_TRUE(s->is_specular());
      float chosen = s->is_transmission() ? 1 - fresnel : fresnel;
      EXPECT_NEAR(s->pdf, chosen, 1e-6f);
      total += s->pdf * s->f.r * abs_cos_theta(s->wi) / s->pdf * (chosen > 0);
      if (s->is_transmission()) {
        // Snell's law, and the radiance scale 1/eta^2 of the path's relative index.
        float sin_o = std::sin(radians(theta)), sin_i = sin_theta(s->wi);
        EXPECT_NEAR(sin_i * (wo.z > 0 ? 1.5f : 1.0f), sin_o * (wo.z > 0 ? 1.0f : 1.5f), 1e-5f);
        auto r = glass.sample_f(wo, uc, {0.5f, 0.5f}, TransportMode::Radiance);
        EXPECT_NEAR(r->f.r / s->f.r, 1 / sqr(s->eta), 1e-5f);
      }
    }
    // R + T = 1 (beyond the critical angle, R = 1 alone).
    EXPECT_NEAR(total, 1, 1e-5f) << theta;
  }
  auto normal = glass.sample_f(Vec3(0, 0, 1), 0.01f, {0.5f, 0.5f}, TransportMode::Importance);
  EXPECT_TRUE(normal && !normal->is_transmission());
  EXPECT_NEAR(normal->pdf, 0.04f, 1e-6f);
}

TEST(Energy, IndexMatchedDielectricPassesLightThrough) {
  DielectricBxDF matched(1, TrowbridgeReitz(0.5f, 0.5f));
  EXPECT_EQ(matched.flags(), unsigned(kTransmission | kSpecular));
  Vec3 wo = direction_deg(35, 80);
  auto s = matched.sample_f(wo, 0.99f, {0.3f, 0.6f}, TransportMode::Radiance);
  ASSERT_TRUE(s);
  EXPECT_NEAR(length(s->wi + wo), 0, 1e-6f);
  EXPECT_NEAR(s->f.r * abs_cos_theta(s->wi) / s->pdf, 1, 1e-6f);
}

TEST(Energy, RoughLobesConserveEnergyAndMatchTheirSampling) {
  struct Case {
    const char* name;
    const BxDF* bxdf;
    float theta;
    double min_albedo;
  };
  ConductorBxDF sharp_mirror(TrowbridgeReitz(0.05f, 0.05f), RGB(1), RGB(1000));
  ConductorBxDF mirror(TrowbridgeReitz(0.3f, 0.3f), RGB(1), RGB(1000));
  ConductorBxDF rough_mirror(TrowbridgeReitz(0.8f, 0.5f), RGB(1), RGB(1000));
  DielectricBxDF sharp_glass(1.5f, TrowbridgeReitz(0.05f, 0.05f));
  DielectricBxDF glass(1.5f, TrowbridgeReitz(0.3f, 0.3f));
  DielectricBxDF rough_glass(1.5f, TrowbridgeReitz(0.7f, 0.7f));
  // Single-scattering microfacet models lose the energy of multiple bounces between
  // microfacets (nothing when nearly smooth, tens of percent when rough and grazing: GGX
  // has long tails), and never create energy.
  for (Case c : {Case{"sharp mirror", &sharp_mirror, 30, 0.99},
                 Case{"mirror", &mirror, 30, 0.8},
                 Case{"rough mirror", &rough_mirror, 60, 0.5},
                 Case{"sharp glass", &sharp_glass, 20, 0.99},
                 Case{"glass", &glass, 20, 0.85},
                 Case{"glass from inside", &glass, 160, 0.8},
                 Case{"rough glass", &rough_glass, 70, 0.6}}) {
    Vec3 wo = direction_deg(c.theta, 15);
    double integrated = integrated_albedo(*c.bxdf, wo, TransportMode::Importance, 192);
    Estimate sampled = sampled_albedo(*c.bxdf, wo, TransportMode::Importance);
    EXPECT_LE(integrated, 1.0 + 1e-3) << c.name;
    EXPECT_GT(integrated, c.min_albedo) << c.name;
    EXPECT_NEAR(sampled.mean, integrated, 4 * sampled.error + 2e-3) << c.name;
  }
}

TEST(Energy, SampledValuesAgreeWithEvaluation) {
  ConductorBxDF metal(TrowbridgeReitz(0.2f, 0.5f), RGB(0.2f, 0.9f, 1.1f), RGB(3.9f, 2.4f, 2.1f));
  DielectricBxDF glass(1.5f, TrowbridgeReitz(0.4f, 0.4f));
  DiffuseBxDF matte(RGB(0.6f));
  PCG32 rng(3, 4);
  for (const BxDF* bxdf : {static_cast<const BxDF*>(&metal), static_cast<const BxDF*>(&glass),
                           static_cast<const BxDF*>(&matte)})
    for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance})
      for (int i = 0; i < 2000; ++i) {
        Vec3 wo = direction_deg(180 * rng.uniform(), 360 * rng.uniform());
        auto s = bxdf->sample_f(wo, rng.uniform(), {rng.uniform(), rng.uniform()}, mode);
        if (!s) continue;
        float pdf = bxdf->pdf(wo, s->wi, mode);
        RGB f = bxdf->f(wo, s->wi, mode);
        EXPECT_NEAR(s->pdf, pdf, 1e-3f * std::max(1.0f, pdf));
        EXPECT_NEAR(s->f.g, f.g, 1e-3f * std::max(1.0f, f.g));
      }
}

TEST(Energy, DiffuseTransmissionSplitsIntoItsTwoAlbedos) {
  DiffuseTransmissionBxDF bxdf(RGB(0.2f, 0.5f, 0.3f), RGB(0.6f, 0.3f, 0.1f));
  for (float theta : {10.0f, 60.0f, 130.0f}) {
    Vec3 wo = direction_deg(theta, 15);
    // The integral over the sphere: reflectance + transmittance (green 0.5 + 0.3).
    EXPECT_NEAR(integrated_albedo(bxdf, wo, TransportMode::Radiance, 64), 0.8, 1e-4);
    Estimate e = sampled_albedo(bxdf, wo, TransportMode::Radiance, 20000);
    EXPECT_NEAR(e.mean, 0.8, 4 * e.error + 1e-6);
  }
  // Reflected samples weigh R / P(reflect), transmitted ones T / P(transmit), with the choice
  // in proportion to the largest channels, 0.5 and 0.6.
  Vec3 wo = direction_deg(30);
  auto reflected = bxdf.sample_f(wo, 0.2f, {0.3f, 0.7f}, TransportMode::Radiance);
  auto transmitted = bxdf.sample_f(wo, 0.9f, {0.3f, 0.7f}, TransportMode::Radiance);
  ASSERT_TRUE(reflected && transmitted);
  EXPECT_GT(reflected->wi.z, 0);
  EXPECT_LT(transmitted->wi.z, 0);
  EXPECT_NEAR((reflected->f * abs_cos_theta(reflected->wi) / reflected->pdf).g, 0.5f * 1.1f / 0.5f, 1e-5f);
  EXPECT_NEAR((transmitted->f * abs_cos_theta(transmitted->wi) / transmitted->pdf).r, 0.6f * 1.1f / 0.6f, 1e-5f);
  EXPECT_EQ(transmitted->flags, unsigned(kTransmission | kDiffuse));
  EXPECT_EQ(DiffuseTransmissionBxDF(RGB(0), RGB(0)).flags(), 0u);
  // Reciprocal on each side, and the same across the surface both ways.
  Vec3 wi = direction_deg(50, 200), below = direction_deg(120, 80);
  EXPECT_FLOAT_EQ(bxdf.f(wo, wi, TransportMode::Radiance).g, bxdf.f(wi, wo, TransportMode::Radiance).g);
  EXPECT_FLOAT_EQ(bxdf.f(wo, below, TransportMode::Radiance).g, bxdf.f(below, wo, TransportMode::Radiance).g);
  EXPECT_FLOAT_EQ(bxdf.f(wo, below, TransportMode::Radiance).g, 0.3f / float(kPi));
}

TEST(Energy, ThinDielectricReflectsTheSlabFresnelAndLosesNothing) {
  // At normal incidence one face reflects r = ((1.5 - 1) / (1.5 + 1))^2 = 0.04; the slab's
  // interreflections give R = 2r / (1 + r) = 0.0769231.
  EXPECT_NEAR(ThinDielectricBxDF::reflectance(1, 1.5f), 0.08 / 1.04, 1e-6);
  EXPECT_NEAR(ThinDielectricBxDF::reflectance(-1, 1.5f), 0.08 / 1.04, 1e-6);
  EXPECT_EQ(ThinDielectricBxDF::reflectance(0.5f, 1), 0);  // index-matched: all goes through
  ThinDielectricBxDF pane(1.5f, RGB(1), RGB(1));
  for (float theta : {0.0f, 45.0f, 80.0f, 160.0f}) {
    Vec3 wo = direction_deg(theta, 40);
    float r = ThinDielectricBxDF::reflectance(cos_theta(wo), 1.5f);
    int reflections = 0;
    constexpr int kN = 20000;
    PCG32 rng(3, 4);
    for (int i = 0; i < kN; ++i) {
      auto s = pane.sample_f(wo, rng.uniform(), {0.5f, 0.5f}, TransportMode::Radiance);
      ASSERT_TRUE(s);
      // Either the mirror direction or straight through, each weighing exactly 1.
      EXPECT_NEAR((s->f * abs_cos_theta(s->wi) / s->pdf).g, 1, 1e-5f);
      if (s->flags & kReflection) {
        ++reflections;
        EXPECT_NEAR(s->wi.z, wo.z, 1e-6f);
        EXPECT_NEAR(s->wi.x, -wo.x, 1e-6f);
      } else {
        EXPECT_EQ(s->wi, -wo);
        EXPECT_EQ(s->eta, 1);  // no refraction: no radiance scaling by eta^2
      }
    }
    double sd = std::sqrt(r * (1 - r) / kN);
    EXPECT_NEAR(double(reflections) / kN, r, 5 * sd + 1e-9) << "theta " << theta;
  }
  EXPECT_EQ(pane.f(direction_deg(30), direction_deg(150), TransportMode::Radiance), RGB(0));
}

// The tints scale each lobe's weight and leave the lobe frequencies alone.
TEST(Energy, ThinDielectricTintsScaleEachLobe) {
  RGB reflection(0.2f, 0.5f, 1), transmission(1, 0.6f, 0.1f);
  ThinDielectricBxDF pane(1.5f, reflection, transmission);
  Vec3 wo = direction_deg(30, 10);
  auto mirror = pane.sample_f(wo, 0.01f, {0.5f, 0.5f}, TransportMode::Radiance);
  auto through = pane.sample_f(wo, 0.99f, {0.5f, 0.5f}, TransportMode::Radiance);
  ASSERT_TRUE(mirror && through);
  ASSERT_TRUE(mirror->flags & kReflection);
  ASSERT_TRUE(through->flags & kTransmission);
  RGB w_r = mirror->f * abs_cos_theta(mirror->wi) / mirror->pdf;
  RGB w_t = through->f * abs_cos_theta(through->wi) / through->pdf;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(w_r[c], reflection[c], 1e-6f);
    EXPECT_NEAR(w_t[c], transmission[c], 1e-6f);
  }
  float r = ThinDielectricBxDF::reflectance(cos_theta(wo), 1.5f);
  EXPECT_NEAR(mirror->pdf, r, 1e-6f);
  EXPECT_NEAR(through->pdf, 1 - r, 1e-6f);
}

TEST(Energy, ReflectionIsReciprocal) {
  ConductorBxDF metal(TrowbridgeReitz(0.3f, 0.1f), RGB(0.2f), RGB(3.9f));
  DielectricBxDF glass(1.5f, TrowbridgeReitz(0.4f, 0.4f));
  PCG32 rng(5, 6);
  for (int i = 0; i < 500; ++i) {
    Vec3 wo = direction_deg(89 * rng.uniform(), 360 * rng.uniform());
    Vec3 wi = direction_deg(89 * rng.uniform(), 360 * rng.uniform());
    for (const BxDF* bxdf : {static_cast<const BxDF*>(&metal),
                             static_cast<const BxDF*>(&glass)}) {
      float a = bxdf->f(wo, wi, TransportMode::Radiance).r;
      float b = bxdf->f(wi, wo, TransportMode::Radiance).r;
      EXPECT_NEAR(a, b, 1e-4f * std::max(1.0f, a));
    }
    // Through the glass, the radiance BTDF is the adjoint of the importance one.
    Vec3 below(wi.x, wi.y, -wi.z);
    EXPECT_NEAR(glass.f(below, wo, TransportMode::Radiance).r,
                glass.f(wo, below, TransportMode::Importance).r, 1e-4f);
  }
}

}  // namespace
}  // namespace entropic
