#include "materials/layered_bxdf.h"

#include <bit>

#include "core/rng.h"
#include "core/sampling.h"
#include "materials/fresnel.h"
#include "materials/henyey_greenstein.h"

namespace entropic {

namespace {

uint64_t hash_direction(const Vec3& w) {
  return hash_values({std::bit_cast<uint32_t>(w.x), std::bit_cast<uint32_t>(w.y),
                      std::bit_cast<uint32_t>(w.z)});
}

// The walk's random numbers, from a generator seeded by the directions of the query.
class WalkRandom {
 public:
  WalkRandom(uint64_t a, uint64_t b) : rng_(a, b) {}
  float next() { return rng_.uniform(); }
  Point2 next2() {
    float x = next();
    return {x, next()};
  }

 private:
  PCG32 rng_;
};

TransportMode adjoint(TransportMode mode) {
  return mode == TransportMode::Radiance ? TransportMode::Importance : TransportMode::Radiance;
}

// Transmittance of a slab of height dz (in mean free paths) along w.
float transmittance(float dz, const Vec3& w) {
  if (std::abs(dz) <= std::numeric_limits<float>::min()) return 1;
  return std::exp(-std::abs(dz / w.z));
}

bool usable(const std::optional<BSDFSample>& s) {
  return s && !s->f.is_black() && s->pdf > 0 && s->wi.z != 0;
}

float sample_exponential(float u, float a) { return -std::log(1 - u) / a; }

}  // namespace

template <typename Bottom>
unsigned LayeredBxDF<Bottom>::flags() const {
  unsigned f = kReflection;
  if (top_.is_specular()) f |= kSpecular;
  // A scattering medium makes the layer diffuse even over a black base (pbrt-v4's `|| albedo`):
  // its light leaves in every direction.
  if ((bottom_.flags() & kDiffuse) || !layer_.albedo.is_black()) f |= kDiffuse;
  else if (!top_.is_specular() || (bottom_.flags() & kGlossy)) f |= kGlossy;
  return f;
}

template <typename Bottom>
float LayeredBxDF<Bottom>::connection_pdf(const Vec3& wi, const Vec3& w, TransportMode mode) const {
  // The density of the transmission sample from wi (the other strategy for the last segment)
  // producing the inside direction -w: both MIS weights must measure the same direction.
  return top_.pdf(wi, -w, adjoint(mode), DielectricLobes::Transmission);
}

template <typename Bottom>
RGB LayeredBxDF<Bottom>::f(const Vec3& wo_in, const Vec3& wi_in, TransportMode mode) const {
  // The base transmits nothing, so neither does the layer.
  if (!same_hemisphere(wo_in, wi_in)) return RGB(0);
  // Two-sided: the coating is on whichever side wo is.
  Vec3 wo = wo_in.z > 0 ? wo_in : -wo_in, wi = wo_in.z > 0 ? wi_in : -wi_in;
  const float thickness = std::max(layer_.thickness, std::numeric_limits<float>::min());
  const bool specular_top = top_.is_specular();
  const bool medium = !layer_.albedo.is_black();
  HenyeyGreenstein phase(layer_.g);
  WalkRandom rnd(hash_direction(wo), hash_direction(wi));

  // Light reflected by the coating itself, then the random walks that enter it at wo and
  // leave it at wi (connected to wi through a transmission sample from wi).
  RGB f = top_.f(wo, wi, mode) * float(layer_.samples);
  for (int s = 0; s < layer_.samples; ++s) {
    auto wos = top_.sample_f(wo, rnd.next(), rnd.next2(), mode, DielectricLobes::Transmission);
    if (!usable(wos)) continue;
    auto wis = top_.sample_f(wi, rnd.next(), rnd.next2(), adjoint(mode),
                             DielectricLobes::Transmission);
    if (!usable(wis)) continue;
    RGB beta = wos->f * abs_cos_theta(wos->wi) / wos->pdf;
    float z = thickness;
    Vec3 w = wos->wi;
    for (int depth = 0; depth < layer_.max_depth; ++depth) {
      if (depth > 3 && beta.max_component() < 0.25f) {  // Russian roulette
        float q = std::max(0.0f, 1 - beta.max_component());
        if (rnd.next() < q) break;
        beta = beta / (1 - q);
      }
      if (!medium) {
        z = z == thickness ? 0 : thickness;
        beta *= transmittance(thickness, w);
      } else {
        float zp = w.z > 0 ? z + sample_exponential(rnd.next(), 1 / abs_cos_theta(w))
                           : z - sample_exponential(rnd.next(), 1 / abs_cos_theta(w));
        if (zp == z) continue;
        if (0 < zp && zp < thickness) {
          // Scattering in the medium: connect to wi through the coating, then continue.
          float wt = specular_top ? 1
                                  : power_heuristic(1, wis->pdf, 1, phase.p(-w, -wis->wi));
          f += beta * layer_.albedo * (phase.p(-w, -wis->wi) * wt *
                                       transmittance(zp - thickness, wis->wi) / wis->pdf) *
               wis->f;
          PhaseSample ps = phase.sample_p(-w, rnd.next2());
          if (ps.p == 0 || ps.wi.z == 0) continue;
          beta *= layer_.albedo;  // p / pdf = 1
          w = ps.wi;
          z = zp;
          if (w.z > 0 && !specular_top) {  // heading for the coating: MIS with wis above
            RGB f_exit = top_.f(-w, wi, mode);
            if (!f_exit.is_black())
              f += beta * f_exit *
                   (transmittance(zp - thickness, w) *
                    power_heuristic(1, ps.p, 1, connection_pdf(wi, w, mode)));
          }
          continue;
        }
        z = std::clamp(zp, 0.0f, thickness);
      }
      if (z == thickness) {
        // Back at the coating from inside: transmission out is accounted for by the
        // connections, so only reflection continues the walk.
        auto bs = top_.sample_f(-w, rnd.next(), rnd.next2(), mode, DielectricLobes::Reflection);
        if (!usable(bs)) break;
        beta *= bs->f * (abs_cos_theta(bs->wi) / bs->pdf);
        w = bs->wi;
        continue;
      }
      // At the base: connect to wi through the coating (a mirror base cannot be connected
      // to), then bounce.
      if (!specular_bottom()) {
        float wt = specular_top
                       ? 1
                       : power_heuristic(1, wis->pdf, 1, bottom_.pdf(-w, -wis->wi, mode));
        f += beta * bottom_.f(-w, -wis->wi, mode) *
             (abs_cos_theta(wis->wi) * wt * transmittance(thickness, wis->wi) / wis->pdf) *
             wis->f;
      }
      auto bs = bottom_.sample_f(-w, rnd.next(), rnd.next2(), mode);
      if (!usable(bs)) break;
      beta *= bs->f * (abs_cos_theta(bs->wi) / bs->pdf);
      w = bs->wi;
      if (!specular_top) {  // the bounce may leave through the rough coating towards wi
        RGB f_exit = top_.f(-w, wi, mode);
        if (!f_exit.is_black()) {
          // After a mirror base no connection could have found this exit: no MIS.
          float wt = specular_bottom()
                         ? 1
                         : power_heuristic(1, bs->pdf, 1, connection_pdf(wi, w, mode));
          f += beta * f_exit * (transmittance(thickness, bs->wi) * wt);
        }
      }
    }
  }
  return f / float(layer_.samples);
}

template <typename Bottom>
std::optional<BSDFSample> LayeredBxDF<Bottom>::sample_f(const Vec3& wo_in, float uc, Point2 u,
                                                        TransportMode mode) const {
  const bool flip = wo_in.z < 0;
  const Vec3 wo = flip ? -wo_in : wo_in;
  auto bs = top_.sample_f(wo, uc, u, mode, DielectricLobes::All);
  if (!usable(bs)) return std::nullopt;
  if (bs->flags & kReflection) {  // reflected by the coating
    if (flip) bs->wi = -bs->wi;
    bs->pdf_is_proportional = true;
    return bs;
  }
  // Follow the refracted light through the layer until it leaves.
  const float thickness = std::max(layer_.thickness, std::numeric_limits<float>::min());
  const bool medium = !layer_.albedo.is_black();
  HenyeyGreenstein phase(layer_.g);
  WalkRandom rnd(hash_direction(wo), hash_values({std::bit_cast<uint32_t>(uc),
                                                  std::bit_cast<uint32_t>(u.x),
                                                  std::bit_cast<uint32_t>(u.y)}));
  Vec3 w = bs->wi;
  bool specular_path = bs->is_specular();
  RGB f = bs->f * abs_cos_theta(bs->wi);
  float pdf = bs->pdf;
  float z = thickness;
  for (int depth = 0; depth < layer_.max_depth; ++depth) {
    float rr_beta = f.max_component() / pdf;
    if (depth > 3 && rr_beta < 0.25f) {  // Russian roulette
      float q = std::max(0.0f, 1 - rr_beta);
      if (rnd.next() < q) return std::nullopt;
      pdf *= 1 - q;
    }
    if (w.z == 0) return std::nullopt;
    if (medium) {
      float dz = sample_exponential(rnd.next(), 1 / abs_cos_theta(w));
      float zp = w.z > 0 ? z + dz : z - dz;
      if (zp == z) return std::nullopt;
      if (0 < zp && zp < thickness) {
        PhaseSample ps = phase.sample_p(-w, rnd.next2());
        if (ps.p == 0 || ps.wi.z == 0) return std::nullopt;
        f *= layer_.albedo * ps.p;
        pdf *= ps.p;
        specular_path = false;
        w = ps.wi;
        z = zp;
        continue;
      }
      z = std::clamp(zp, 0.0f, thickness);
    } else {
      z = z == thickness ? 0 : thickness;
      f *= transmittance(thickness, w);
    }
    auto next = z == 0 ? bottom_.sample_f(-w, rnd.next(), rnd.next2(), mode)
                       : top_.sample_f(-w, rnd.next(), rnd.next2(), mode, DielectricLobes::All);
    if (!usable(next)) return std::nullopt;
    f *= next->f;
    pdf *= next->pdf;
    specular_path &= next->is_specular();
    w = next->wi;
    if (next->is_transmission()) {  // out through the coating
      BSDFSample out;
      out.f = f;
      out.wi = flip ? -w : w;
      out.pdf = pdf;
      out.flags = (same_hemisphere(wo, w) ? kReflection : kTransmission) |
                  (specular_path ? kSpecular : kGlossy);
      out.pdf_is_proportional = true;
      return out;
    }
    f *= abs_cos_theta(next->wi);
  }
  return std::nullopt;
}

template <typename Bottom>
float LayeredBxDF<Bottom>::pdf(const Vec3& wo_in, const Vec3& wi_in, TransportMode mode) const {
  if (!same_hemisphere(wo_in, wi_in)) return 0;
  Vec3 wo = wo_in.z > 0 ? wo_in : -wo_in, wi = wo_in.z > 0 ? wi_in : -wi_in;
  WalkRandom rnd(hash_direction(wi), hash_direction(wo));
  // An estimate for MIS, not the exact density of sample_f(): the coating's reflection (exact)
  // plus the light that enters, weighted by the Fresnel transmittance at wo, estimated by the
  // paths that bounce once off the base (transmission, reflection, transmission), mixed with
  // a uniform density so that multiply-scattered directions are not given too small a pdf.
  float reflected = top_.pdf(wo, wi, mode, DielectricLobes::All);
  float entered = 0;
  for (int s = 0; s < layer_.samples; ++s) {
    auto wos = top_.sample_f(wo, rnd.next(), rnd.next2(), mode, DielectricLobes::Transmission);
    auto wis = top_.sample_f(wi, rnd.next(), rnd.next2(), adjoint(mode),
                             DielectricLobes::Transmission);
    if (!usable(wos) || !usable(wis)) continue;
    if (top_.is_specular()) {
      entered += bottom_.pdf(-wos->wi, -wis->wi, mode);
      continue;
    }
    // Two strategies for the base bounce and the exit, combined by MIS (a mirror base only
    // has the second).
    auto rs = bottom_.sample_f(-wos->wi, rnd.next(), rnd.next2(), mode);
    if (!usable(rs)) continue;
    float t_pdf = top_.pdf(-rs->wi, wi, mode, DielectricLobes::All);
    if (specular_bottom()) {
      entered += t_pdf;
      continue;
    }
    float r_pdf = bottom_.pdf(-wos->wi, -wis->wi, mode);
    entered += power_heuristic(1, wis->pdf, 1, r_pdf) * r_pdf;
    entered += power_heuristic(1, rs->pdf, 1, t_pdf) * t_pdf;
  }
  entered /= float(layer_.samples);
  float transmitted = 1 - fresnel_dielectric(cos_theta(wo), top_.eta());
  return lerp(0.9f, uniform_hemisphere_pdf(), reflected + transmitted * entered);
}

template class LayeredBxDF<DiffuseBxDF>;
template class LayeredBxDF<ConductorBxDF>;

}  // namespace entropic
