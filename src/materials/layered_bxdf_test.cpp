// The layered BxDFs (coateddiffuse, coatedconductor). Their pdf() is an approximation for
// MIS (not the density of sample_f(), whose pdf is only proportional), so instead of the
// chi-square suite's test the sampled path weights are checked against the stochastic f()
// direction by direction, and energy against closed-form limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "materials/bxdf_test_util.h"
#include "materials/layered_bxdf.h"
#include "materials/fresnel.h"

namespace entropic {
namespace {

using bxdf_testing::direction_deg;

CoatedDiffuseBxDF coated(float eta, float alpha, float reflectance, LayerSettings layer) {
  return CoatedDiffuseBxDF(DielectricBxDF(eta, TrowbridgeReitz(alpha, alpha)),
                           DiffuseBxDF(RGB(reflectance)), layer);
}

LayerSettings thin_layer(int max_depth = 10) {
  LayerSettings layer;
  layer.thickness = 1e-5f;
  layer.max_depth = max_depth;
  return layer;
}

// A coating 0.1 mean free paths thick over a forward-scattering medium of albedo 0.6.
LayerSettings scattering_layer() {
  LayerSettings layer;
  layer.thickness = 0.1f;
  layer.albedo = RGB(0.6f);
  layer.g = 0.3f;
  layer.samples = 2;
  return layer;
}

// The albedo from sample_f() path weights (specular reflection included).
double sampled_albedo(const BxDF& bxdf, const Vec3& wo, int n) {
  PCG32 rng(9, 9);
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    auto s = bxdf.sample_f(wo, rng.uniform(), {rng.uniform(), rng.uniform()},
                           TransportMode::Radiance);
    if (s) sum += s->f.g * abs_cos_theta(s->wi) / s->pdf;
  }
  return sum / n;
}

TEST(CoatedDiffuse, IndexMatchedThinCoatingIsLambertian) {
  // With eta = 1 and no thickness the coating is invisible: f = R / pi exactly.
  CoatedDiffuseBxDF bxdf = coated(1, 0, 0.6f, thin_layer());
  for (float to : {0.0f, 50.0f, 85.0f})
    for (float ti : {10.0f, 70.0f}) {
      Vec3 wo = direction_deg(to, 10), wi = direction_deg(ti, 200);
      EXPECT_NEAR(bxdf.f(wo, wi, TransportMode::Radiance).g, 0.6f / kPi, 1e-4f);
      // Two-sided, and nothing crosses the base.
      EXPECT_NEAR(bxdf.f(-wo, -wi, TransportMode::Radiance).g, 0.6f / kPi, 1e-4f);
      EXPECT_TRUE(bxdf.f(wo, -wi, TransportMode::Radiance).is_black());
      EXPECT_EQ(bxdf.pdf(wo, -wi, TransportMode::Radiance), 0);
    }
}

TEST(CoatedDiffuse, WhiteBaseUnderClearCoatConservesEnergy) {
  // A white base under a lossless smooth coating: everything that enters eventually leaves,
  // less what the depth limit cuts off.
  CoatedDiffuseBxDF bxdf = coated(1.5f, 0, 1, thin_layer(100));
  for (float theta : {0.0f, 60.0f}) {
    double albedo = sampled_albedo(bxdf, direction_deg(theta), 100000);
    EXPECT_NEAR(albedo, 1, 0.01) << theta;
  }
  // A grey base: the specular reflection F plus light that survives internal bounces.
  // With internal reflectance r_i of the coating seen from a Lambertian base, the diffuse
  // part is (1 - F) R (1 - r_i) / (1 - R r_i); r_i for eta 1.5 is 0.596 (integral of
  // Fresnel over the cosine-weighted hemisphere from inside).
  double ri = bxdf_testing::integrate_hemisphere([](const Vec3& w) {
    return fresnel_dielectric(-w.z, 1.5f) * w.z / kPi;
  });
  EXPECT_NEAR(ri, 0.596, 0.002);
  CoatedDiffuseBxDF grey = coated(1.5f, 0, 0.5f, thin_layer(100));
  double fresnel = fresnel_dielectric(1, 1.5f);
  double expected = fresnel + (1 - fresnel) * 0.5 * (1 - ri) / (1 - 0.5 * ri);
  EXPECT_NEAR(sampled_albedo(grey, Vec3(0, 0, 1), 200000), expected, 0.005);
}

// Compares sum(weight * cos) of samples landing in each theta band with the integral of f cos
// over the band; both estimate the same reflected energy, one from sample_f(), one from f().
// The bound is 3% of the band's integral (the stochastic f() and the quadrature) plus three
// standard errors of the sampled sum, measured from the samples themselves.
void expect_sampling_matches_f(const BxDF& bxdf, const Vec3& wo, const char* what) {
  constexpr int kBands = 6, kSamples = 200000;
  std::vector<double> sampled(kBands, 0.0), squares(kBands, 0.0), integrated(kBands, 0.0);
  PCG32 rng(21, 1);
  double specular = 0;
  for (int i = 0; i < kSamples; ++i) {
    auto s = bxdf.sample_f(wo, rng.uniform(), {rng.uniform(), rng.uniform()},
                           TransportMode::Radiance);
    if (!s) continue;
    double w = s->f.g * abs_cos_theta(s->wi) / s->pdf / kSamples;
    if (s->is_specular()) {
      specular += w;
      continue;
    }
    ASSERT_GT(s->wi.z, 0) << what;
    ASSERT_TRUE(s->pdf_is_proportional) << what;
    const int band = std::min(int(spherical_theta(s->wi) / (kPi / 2) * kBands), kBands - 1);
    sampled[band] += w;
    squares[band] += w * w;
  }
  double total_sampled = specular, total_integrated = 0;
  for (int b = 0; b < kBands; ++b) {
    for (int j = 0; j < 24; ++j)
      integrated[b] += bxdf_testing::integrate_cell(
          [&](const Vec3& wi) {
            return double(bxdf.f(wo, wi, TransportMode::Radiance).g) * wi.z;
          },
          kPi / 2 * b / kBands, kPi / 2 * (b + 1) / kBands, 2 * kPi * j / 24,
          2 * kPi * (j + 1) / 24, 2);
    // w is a sample's share of the sum (its weight / kSamples): the sum's variance is
    // sum(w^2) - sum(w)^2 / kSamples.
    const double standard_error =
        std::sqrt(std::max(0.0, squares[b] - sampled[b] * sampled[b] / kSamples));
    EXPECT_NEAR(sampled[b], integrated[b], 0.03 * integrated[b] + 1e-3 + 3 * standard_error)
        << what << " band " << b;
    total_sampled += sampled[b];
    total_integrated += integrated[b];
  }
  if (bxdf.flags() & kSpecular) total_integrated += fresnel_dielectric(wo.z, 1.5f);
  EXPECT_NEAR(total_sampled, total_integrated, 0.01) << what;
  EXPECT_LT(total_sampled, 1) << what;
}

// A conductor of normal-incidence reflectance r (eta = 1, k = 2 sqrt(r) / sqrt(1 - r)) under
// a coating of index `eta`.
CoatedConductorBxDF coated_metal(float eta, float coat_alpha, float metal_alpha, float r,
                                 LayerSettings layer) {
  float k = 2 * std::sqrt(r) / std::sqrt(1 - r);
  return CoatedConductorBxDF(DielectricBxDF(eta, TrowbridgeReitz(coat_alpha, coat_alpha)),
                             ConductorBxDF(TrowbridgeReitz(metal_alpha, metal_alpha), RGB(1),
                                           RGB(k)),
                             layer);
}

TEST(CoatedConductor, IndexMatchedThinCoatingIsTheConductor) {
  // eta = 1 lets everything through the coating: f is the bare rough metal's.
  CoatedConductorBxDF bxdf = coated_metal(1, 0, 0.3f, 0.7f, thin_layer());
  ConductorBxDF metal(TrowbridgeReitz(0.3f, 0.3f), RGB(1), RGB(2 * std::sqrt(0.7f) / std::sqrt(0.3f)));
  for (float to : {0.0f, 40.0f, 75.0f})
    for (float ti : {5.0f, 35.0f, 70.0f}) {
      Vec3 wo = direction_deg(to, 10), wi = direction_deg(ti, 170);
      float expected = metal.f(wo, wi, TransportMode::Radiance).g;
      EXPECT_NEAR(bxdf.f(wo, wi, TransportMode::Radiance).g, expected, 1e-4f * expected + 1e-6f)
          << to << " " << ti;
      EXPECT_TRUE(bxdf.f(wo, -wi, TransportMode::Radiance).is_black());
    }
  EXPECT_EQ(bxdf.flags(), unsigned(kReflection | kSpecular | kGlossy));
}

TEST(CoatedConductor, MirrorUnderClearCoatConservesEnergy) {
  // A lossless mirror under a lossless smooth coating returns everything (but what the depth
  // limit cuts off), at every angle.
  CoatedConductorBxDF mirror = coated_metal(1.5f, 0, 0, 0.99999f, thin_layer(100));
  for (float theta : {0.0f, 45.0f, 80.0f})
    EXPECT_NEAR(sampled_albedo(mirror, direction_deg(theta), 50000), 1, 0.005) << theta;
  // A grey mirror at normal incidence, where every bounce stays normal: the coat reflects
  // F = 0.04, the rest bounces between the metal (r) and the coat's underside (F):
  // F + (1 - F)^2 r / (1 - r F).
  const double F = fresnel_dielectric(1, 1.5f), r = 0.5;
  CoatedConductorBxDF grey = coated_metal(1.5f, 0, 0, float(r), thin_layer(100));
  EXPECT_NEAR(sampled_albedo(grey, Vec3(0, 0, 1), 200000), F + sqr(1 - F) * r / (1 - r * F),
              0.004);
}

TEST(CoatedConductor, SampledWeightsMatchEvaluation) {
  LayerSettings medium = scattering_layer();
  expect_sampling_matches_f(coated_metal(1.5f, 0, 0.3f, 0.8f, thin_layer()),
                            direction_deg(30, 40), "smooth coating over a rough metal");
  expect_sampling_matches_f(coated_metal(1.5f, 0.3f, 0.2f, 0.8f, thin_layer()),
                            direction_deg(60, 40), "rough coating over a rough metal");
  // Over a mirror the walk's exits are peaky, so f() is averaged over more walks.
  LayerSettings walks = thin_layer();
  walks.samples = 8;
  expect_sampling_matches_f(coated_metal(1.5f, 0.5f, 0, 0.8f, walks), direction_deg(45, 40),
                            "rough coating over a mirror");
  expect_sampling_matches_f(coated_metal(1.5f, 0.3f, 0.4f, 0.6f, medium), direction_deg(20, 40),
                            "rough coating over a scattering medium and a rough metal");
}

TEST(CoatedDiffuse, SampledWeightsMatchEvaluation) {
  LayerSettings medium = scattering_layer();
  expect_sampling_matches_f(coated(1.5f, 0, 0.7f, thin_layer()), direction_deg(30, 40),
                            "smooth coating");
  expect_sampling_matches_f(coated(1.5f, 0.3f, 0.7f, thin_layer()), direction_deg(60, 40),
                            "rough coating");
  expect_sampling_matches_f(coated(1.5f, 0.3f, 0.5f, medium), direction_deg(20, 40),
                            "rough coating over a scattering medium");
  expect_sampling_matches_f(coated(1.5f, 0, 0.5f, medium), direction_deg(45, 40),
                            "smooth coating over a scattering medium");
}

// The path tracer samples lights only where the flags admit a non-specular lobe, yet weights
// BSDF-sampled emission by MIS wherever a sample is non-specular: flags that hide a lobe lose
// its direct light. A smooth coat over a black base scatters non-specularly only through the
// medium between them, and then in every direction (pbrt-v4: `|| albedo`).
TEST(CoatedDiffuse, FlagsNameEveryLobeItSamples) {
  auto non_specular_samples = [](const CoatedDiffuseBxDF& bxdf) {
    PCG32 rng(5, 3);
    int n = 0;
    for (int i = 0; i < 10000; ++i) {
      auto s = bxdf.sample_f(direction_deg(30), rng.uniform(), {rng.uniform(), rng.uniform()},
                             TransportMode::Radiance);
      n += s && !s->is_specular();
    }
    return n;
  };
  Vec3 wo = direction_deg(30, 0), wi = direction_deg(50, 120);  // not the mirror direction
  LayerSettings medium;
  medium.thickness = 0.1f;
  medium.albedo = RGB(0.8f);
  medium.samples = 32;  // f() is a random-walk estimate: one walk rarely scatters
  CoatedDiffuseBxDF scattering = coated(1.5f, 0, 0, medium);
  EXPECT_GT(non_specular_samples(scattering), 0);
  EXPECT_GT(scattering.f(wo, wi, TransportMode::Radiance).g, 0);
  EXPECT_EQ(scattering.flags(), unsigned(kReflection | kSpecular | kDiffuse));
  // Without the medium only the coat's mirror reflection is left.
  CoatedDiffuseBxDF clear = coated(1.5f, 0, 0, thin_layer());
  EXPECT_EQ(non_specular_samples(clear), 0);
  EXPECT_TRUE(clear.f(wo, wi, TransportMode::Radiance).is_black());
  EXPECT_EQ(clear.flags(), unsigned(kReflection | kSpecular));
}

TEST(CoatedDiffuse, EstimatesAreDeterministicAndReciprocalOnAverage) {
  // Each direction's f() is its own stochastic estimate: 4096 walks put their noise (about
  // 4% apart at 256 walks, for another compiler's seeds) well inside the 3% bound.
  LayerSettings layer = thin_layer();
  layer.samples = 4096;
  CoatedDiffuseBxDF bxdf = coated(1.5f, 0.4f, 0.8f, layer);
  Vec3 a = direction_deg(20, 0), b = direction_deg(65, 150);
  RGB fab = bxdf.f(a, b, TransportMode::Radiance);
  EXPECT_EQ(fab, bxdf.f(a, b, TransportMode::Radiance));  // seeded by the directions
  EXPECT_NEAR(fab.g, bxdf.f(b, a, TransportMode::Radiance).g, 0.03 * fab.g);
  EXPECT_GT(bxdf.pdf(a, b, TransportMode::Radiance), 0);
  EXPECT_EQ(bxdf.flags(), unsigned(kReflection | kDiffuse));
  EXPECT_EQ(coated(1.5f, 0, 0.8f, layer).flags(), unsigned(kReflection | kSpecular | kDiffuse));
}

}  // namespace
}  // namespace entropic
