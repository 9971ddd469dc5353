// Lambertian reflection and Lambertian transmission (to the other side): paper, lamp shades,
// frosted panes. pbrt-v4's DiffuseTransmissionBxDF semantics.
#pragma once

#include "materials/bsdf.h"

namespace entropic {

class DiffuseTransmissionBxDF final : public BxDF {
 public:
  DiffuseTransmissionBxDF(const RGB& reflectance, const RGB& transmittance)
      : r_(reflectance), t_(transmittance) {}

  unsigned flags() const override;
  RGB f(const Vec3& wo, const Vec3& wi, TransportMode mode) const override;
  // Picks reflection or transmission in proportion to the largest channel of each.
  std::optional<BSDFSample> sample_f(const Vec3& wo, float uc, Point2 u,
                                     TransportMode mode) const override;
  float pdf(const Vec3& wo, const Vec3& wi, TransportMode mode) const override;

 private:
  float reflect_probability() const;

  RGB r_, t_;
};

}  // namespace entropic
