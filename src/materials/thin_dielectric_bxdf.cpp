#include "materials/thin_dielectric_bxdf.h"

#include "materials/fresnel.h"

namespace entropic {

float ThinDielectricBxDF::reflectance(float cos_theta, float eta) {
  float r = fresnel_dielectric(std::abs(cos_theta), eta);
  if (r >= 1) return 1;
  float t = 1 - r;
  return r + t * t * r / (1 - r * r);
}

std::optional<BSDFSample> ThinDielectricBxDF::sample_f(const Vec3& wo, float uc, Point2,
                                                       TransportMode) const {
  float r = reflectance(cos_theta(wo), eta_), t = 1 - r;
  BSDFSample s;
  if (uc < r) {  // r + t = 1: the lobes are chosen by their weights
    s.wi = Vec3(-wo.x, -wo.y, wo.z);
    s.f = reflection_tint_ * (r / abs_cos_theta(s.wi));
    s.pdf = r;
    s.flags = kReflection | kSpecular;
  } else {
    s.wi = -wo;
    s.f = transmission_tint_ * (t / abs_cos_theta(s.wi));
    s.pdf = t;
    s.flags = kTransmission | kSpecular;
  }
  if (!(s.pdf > 0) || abs_cos_theta(s.wi) == 0) return std::nullopt;
  return s;
}

}  // namespace entropic
