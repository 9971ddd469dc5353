#include "materials/diffuse_transmission_bxdf.h"

#include <algorithm>

#include "core/sampling.h"

namespace entropic {

namespace {

float max_channel(const RGB& c) { return std::max({c.r, c.g, c.b}); }

}  // namespace

unsigned DiffuseTransmissionBxDF::flags() const {
  unsigned f = (r_.is_black() ? 0u : unsigned(kReflection)) |
               (t_.is_black() ? 0u : unsigned(kTransmission));
  return f ? f | kDiffuse : 0u;
}

float DiffuseTransmissionBxDF::reflect_probability() const {
  float pr = max_channel(r_), pt = max_channel(t_);
  return pr + pt > 0 ? pr / (pr + pt) : 0;
}

RGB DiffuseTransmissionBxDF::f(const Vec3& wo, const Vec3& wi, TransportMode) const {
  return (same_hemisphere(wo, wi) ? r_ : t_) * kInvPi;
}

std::optional<BSDFSample> DiffuseTransmissionBxDF::sample_f(const Vec3& wo, float uc, Point2 u,
                                                            TransportMode) const {
  if (!flags()) return std::nullopt;
  float pr = reflect_probability();
  bool reflect = uc < pr;
  Vec3 wi = sample_cosine_hemisphere(u);
  // wi on wo's side to reflect, on the other side to transmit.
  if ((wo.z < 0) == reflect) wi.z = -wi.z;
  BSDFSample s;
  s.wi = wi;
  s.f = (reflect ? r_ : t_) * kInvPi;
  s.pdf = (reflect ? pr : 1 - pr) * cosine_hemisphere_pdf(abs_cos_theta(wi));
  s.flags = (reflect ? kReflection : kTransmission) | kDiffuse;
  if (!(s.pdf > 0)) return std::nullopt;
  return s;
}

float DiffuseTransmissionBxDF::pdf(const Vec3& wo, const Vec3& wi, TransportMode) const {
  float pr = reflect_probability();
  return (same_hemisphere(wo, wi) ? pr : 1 - pr) * cosine_hemisphere_pdf(abs_cos_theta(wi));
}

}  // namespace entropic
