// A base BxDF (diffuse or conductor) under a dielectric coating, with an optional scattering
// medium between them: pbrt-v4's stochastic layered BSDF (after Guo et al. 2018,
// "Position-Free Monte Carlo Simulation for Arbitrary Layered BSDFs"), behind its
// coateddiffuse and coatedconductor materials. f() is a random-walk estimate (unbiased up to
// the walk's depth limit); sample_f() returns a path weight with a pdf only proportional to
// the density, and pdf() is an approximation of that density for MIS weights, which
// integrators must call instead (BSDFSample::pdf_is_proportional). The walk's random numbers
// come from a generator seeded by the directions, so each call is deterministic.
#pragma once

#include "materials/bsdf.h"
#include "materials/conductor_bxdf.h"
#include "materials/dielectric_bxdf.h"
#include "materials/diffuse_bxdf.h"

namespace entropic {

struct LayerSettings {
  float thickness = 0.01f;  // in units of the medium's mean free path (sigma_t = 1)
  RGB albedo;               // single-scattering albedo of the medium; black: no medium
  float g = 0;              // Henyey-Greenstein asymmetry of the medium
  int max_depth = 10;       // scattering events per random walk
  int samples = 1;          // random walks per estimate
};

// `Bottom` is a reflecting BxDF (DiffuseBxDF or ConductorBxDF, instantiated in the .cpp).
template <typename Bottom>
class LayeredBxDF final : public BxDF {
 public:
  LayeredBxDF(const DielectricBxDF& top, const Bottom& bottom, const LayerSettings& layer)
      : top_(top), bottom_(bottom), layer_(layer) {}

  unsigned flags() const override;
  RGB f(const Vec3& wo, const Vec3& wi, TransportMode mode) const override;
  std::optional<BSDFSample> sample_f(const Vec3& wo, float uc, Point2 u,
                                     TransportMode mode) const override;
  float pdf(const Vec3& wo, const Vec3& wi, TransportMode mode) const override;
  void regularize() override {
    top_.regularize();
    bottom_.regularize();
  }

 private:
  float connection_pdf(const Vec3& wi, const Vec3& w, TransportMode mode) const;
  bool specular_bottom() const { return bottom_.flags() & kSpecular; }

  DielectricBxDF top_;  // at z = thickness
  Bottom bottom_;       // at z = 0
  LayerSettings layer_;
};

using CoatedDiffuseBxDF = LayeredBxDF<DiffuseBxDF>;
using CoatedConductorBxDF = LayeredBxDF<ConductorBxDF>;

}  // namespace entropic
