// A thin dielectric slab (a window pane, a soap film): light reflects off both faces any
// number of times, and what goes through leaves parallel to where it came from, so there is
// no refraction. pbrt-v4's ThinDielectricBxDF semantics, always perfectly specular, with one
// entropic extension: colour tints of the reflected and transmitted light (MGF's rs and ts
// colours; white in pbrt-v4, where the slab is grey).
#pragma once

#include "materials/bsdf.h"

namespace entropic {

class ThinDielectricBxDF final : public BxDF {
 public:
  // The tints are in [0, 1] per channel: they scale each lobe without changing how often it
  // is sampled.
  ThinDielectricBxDF(float eta, const RGB& reflection_tint, const RGB& transmission_tint)
      : eta_(eta), reflection_tint_(reflection_tint), transmission_tint_(transmission_tint) {}

  // The slab's reflectance at cos_theta: one face's Fresnel R summed over the light bouncing
  // inside, R + T^2 R / (1 - R^2) (no absorption); the transmittance is 1 minus it.
  static float reflectance(float cos_theta, float eta);

  unsigned flags() const override { return kReflection | kTransmission | kSpecular; }
  RGB f(const Vec3&, const Vec3&, TransportMode) const override { return RGB(0); }
  std::optional<BSDFSample> sample_f(const Vec3& wo, float uc, Point2 u,
                                     TransportMode mode) const override;
  float pdf(const Vec3&, const Vec3&, TransportMode) const override { return 0; }

 private:
  float eta_;
  RGB reflection_tint_, transmission_tint_;
};

}  // namespace entropic
