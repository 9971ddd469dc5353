// "volpath": volumetric path tracing as pbrt-v4's VolPathIntegrator does it. Distances in
// media are sampled by delta tracking against the media's majorants (null collisions where
// the real extinction is lower); next-event estimation reaches lights through media by ratio
// tracking, and through surfaces without a BSDF, each segment a query to Embree. Chromatic
// media (RGB coefficients) are handled with pbrt-v4's spectral MIS in RGB: one "hero" channel,
// chosen per camera ray, samples distances and events, and the path keeps the ratios r_u
// (unidirectional) and r_l (light sampling) of every channel's path density to the hero's,
// so that a contribution divided by their channel average is the one-sample balance
// heuristic over the three channels and over light and BSDF/phase sampling.
//
// On surfaces it does what "path" does, except that light and BSDF samples are combined with
// the balance heuristic (pbrt-v4's volpath does so through r_u and r_l) where path uses the
// power heuristic: the two agree within noise on scenes without media, not bitwise.
#include <optional>

#include "core/rng.h"
#include "integrators/light_sample.h"
#include "integrators/path_settings.h"
#include "integrators/transmittance.h"
#include "integrators/ray_integrator.h"
#include "lights/light_sampler.h"
#include "media/majorant_tracking.h"
#include "scene/scene.h"

namespace entropic {
namespace {

// A point that scatters light: on a surface (with its BSDF) or in a medium (with its phase
// function). `medium` is the medium the path reached it in.
struct ScatterVertex {
  LightSampleContext ctx;
  Vec3 wo;
  float time;
  const Medium* medium;
  const SurfaceInteraction* si = nullptr;  // with bsdf; null in a medium
  const BSDF* bsdf = nullptr;
  const HenyeyGreenstein* phase = nullptr;

  // The scattered fraction towards wi (BSDF |cos| or phase value) and its sampling density.
  std::pair<RGB, float> scatter(const Vec3& wi) const {
    if (bsdf) return {bsdf->f(wo, wi) * abs_dot(wi, si->ns), bsdf->pdf(wo, wi)};
    float p = phase->p(wo, wi);
    return {RGB(p), p};
  }
  // The shadow ray towards `target` and the medium it starts in.
  std::pair<Ray, const Medium*> ray_to(const Point3& target) const {
    if (si) return {si->spawn_ray_to(target), si->medium_towards(target - si->p, medium)};
    return {Ray{ctx.p, target - ctx.p, 1 - SurfaceInteraction::kShadowEpsilon, time}, medium};
  }
};

class VolPathIntegrator final : public RayIntegrator {
 public:
  VolPathIntegrator(int max_depth, std::string light_sampler, bool regularize)
      : max_depth_(max_depth),
        light_sampler_kind_(std::move(light_sampler)),
        regularize_(regularize) {}

  bool renders_media() const override { return true; }
  RGB Li(const Scene& scene, const Ray& camera_ray, Sampler& sampler, ScratchBuffer& scratch,
         RayCounters& counters, FirstHit* first_hit) const override;

 protected:
  void prepare(const Scene& scene) override {
    light_sampler_ = make_light_sampler(light_sampler_kind_, scene.lights);
  }

 private:
  // One light sample from `v`, MIS-weighted; `beta` and `r_p` are the path's throughput and
  // ratios up to v.
  RGB sample_direct(const Scene& scene, const ScatterVertex& v, Sampler& sampler,
                    RayCounters& counters, const RGB& beta, const RGB& r_p, int channel) const;

  int max_depth_;
  std::string light_sampler_kind_;
  bool regularize_;
  std::unique_ptr<LightSampler> light_sampler_;
};

RGB VolPathIntegrator::sample_direct(const Scene& scene, const ScatterVertex& v,
                                     Sampler& sampler, RayCounters& counters, const RGB& beta,
                                     const RGB& r_p, int channel) const {
  auto chosen = choose_light_sample(*light_sampler_, v.ctx, sampler);
  if (!chosen) return RGB(0);
  const LightLiSample& ls = chosen->li;
  auto [f, scatter_pdf] = v.scatter(ls.wi);
  if (f.is_black()) return RGB(0);
  auto [ray, medium] = v.ray_to(ls.p_light);
  RGB r_u(1), r_l(1);
  RGB T = ratio_tracking_transmittance(scene, ray, medium, ls.p_light, channel, r_u, r_l,
                                       counters);
  if (T.is_black()) return RGB(0);
  r_l *= r_p * chosen->pdf;
  r_u *= r_p * scatter_pdf;
  RGB contribution = beta * f * T * ls.L;
  if (chosen->light->is_delta()) return contribution / r_l.average();
  return contribution / (r_l + r_u).average();
}

RGB VolPathIntegrator::Li(const Scene& scene, const Ray& camera_ray, Sampler& sampler,
                          ScratchBuffer& scratch, RayCounters& counters,
                          FirstHit* first_hit) const {
  RGB L(0), beta(1), r_u(1), r_l(1);
  Ray ray = camera_ray;
  const Medium* medium = scene.camera_medium;
  const int channel = std::min(2, int(3 * hash_float(camera_ray.o, camera_ray.d)));
  int depth = 0;
  bool specular_bounce = false, any_non_specular_bounce = false;
  float eta_scale = 1;
  LightSampleContext prev_ctx;

  // Emission found by BSDF or phase sampling, weighted against sampling that light directly.
  auto add_emission = [&](const RGB& Le, const Light* light, const SurfaceInteraction* hit) {
    if (depth == 0 || specular_bounce) {
      L += beta * Le / r_u.average();
      return;
    }
    float light_pdf = light_sampler_->pmf(prev_ctx, light) * light->pdf_li(prev_ctx, ray.d, hit);
    L += beta * Le / (r_u + r_l * light_pdf).average();
  };

  for (;;) {
    ++counters.rays;
    std::optional<SurfaceInteraction> si = scene.intersect(ray);
    if (medium) {
      bool scattered = false, terminated = false;
      float u_walk = sampler.get_1d(), u = sampler.get_1d();
      PCG32 rng = walk_rng(u_walk, ray);
      RGB T_maj = sample_majorant_collisions(
          *medium, ray, si ? si->t : kInfinity, u, rng, channel, [&](const MediumCollision& c) {
            const MediumProperties& mp = c.props;
            float pdf_maj = c.T_maj[channel] * c.sigma_maj[channel];
            if (depth < max_depth_ && !mp.Le.is_black()) {
              RGB r_e = r_u * c.sigma_maj * c.T_maj / pdf_maj;
              if (!r_e.is_black())
                L += beta * c.T_maj / pdf_maj * mp.sigma_a * mp.Le / r_e.average();
            }
            MediumEvent event = sample_medium_event(c, channel, rng.uniform());
            if (event == MediumEvent::Absorb) {
              terminated = true;
              return false;
            }
            if (event == MediumEvent::Scatter) {
              if (depth++ >= max_depth_) {
                terminated = true;
                return false;
              }
              weight_scattering(c, channel, beta, r_u);
              if (beta.is_black() || r_u.is_black()) return false;
              Vec3 wo = -normalize(ray.d);
              ScatterVertex v{{c.p, Normal3(0, 0, 0), Normal3(0, 0, 0)}, wo, ray.time, medium};
              v.phase = &medium->phase();
              L += sample_direct(scene, v, sampler, counters, beta, r_u, channel);
              PhaseSample ps = medium->phase().sample_p(wo, sampler.get_2d());
              // Henyey-Greenstein sampling is exact: p / pdf = 1 leaves beta alone.
              r_l = r_u / ps.p;
              prev_ctx = v.ctx;
              ray = Ray{c.p, ps.wi, kInfinity, ray.time};
              scattered = true;
              specular_bounce = false;
              any_non_specular_bounce = true;
              return false;
            }
            if (!weight_null_collision(c, channel, beta, r_u, &r_l)) beta = RGB(0);
            return !beta.is_black();
          });
      if (terminated || beta.is_black() || r_u.is_black()) return L;
      if (scattered) continue;
      if (!weight_passage(T_maj, channel, beta, r_u, &r_l)) return L;
    }

    if (!si) {
      for (const Light* light : scene.infinite_lights) {
        RGB Le = light->Le(ray);
        if (!Le.is_black()) add_emission(Le, light, nullptr);
      }
      break;
    }
    record_first_hit(first_hit, *si, ray);
    if (si->area_light) {
      RGB Le = si->area_light->L(si->p, si->n, si->uv, si->wo);
      if (!Le.is_black()) add_emission(Le, si->area_light, &*si);
    }

    BSDF bsdf = surface_bsdf(*si, scratch);
    if (!bsdf) {  // an interface: the ray goes on, into the medium behind it
      medium = si->medium_towards(ray.d, medium);
      ray = si->spawn_ray(ray.d);
      continue;
    }
    if (depth++ == max_depth_) break;
    if (regularize_ && any_non_specular_bounce) bsdf.regularize();

    if (!bsdf.is_specular_only()) {
      ScatterVertex v{{si->p, si->n, si->ns}, si->wo, si->time, medium, &*si, &bsdf};
      L += sample_direct(scene, v, sampler, counters, beta, r_u, channel);
    }

    float uc = sampler.get_1d();
    Point2 u = sampler.get_2d();
    auto bs = bsdf.sample_f(si->wo, uc, u);
    if (!bs) break;
    beta *= bs->f * (abs_dot(bs->wi, si->ns) / bs->pdf);
    r_l = r_u / (bs->pdf_is_proportional ? bsdf.pdf(si->wo, bs->wi) : bs->pdf);
    specular_bounce = bs->is_specular();
    any_non_specular_bounce |= !specular_bounce;
    if (bs->is_transmission()) eta_scale *= sqr(bs->eta);
    prev_ctx = LightSampleContext{si->p, si->n, si->ns};
    medium = si->medium_towards(bs->wi, medium);
    ray = si->spawn_ray(bs->wi);

    // Russian roulette on the throughput without the radiance scaling of refraction.
    if (!survives_russian_roulette(beta * eta_scale / r_u.average(), depth, sampler, beta))
      break;
    if (beta.is_black()) break;
  }
  return L;
}

const Registrar kRegistrar(
    integrator_registry(),
    PluginInfo{"", "volpath",
               "Volumetric path tracing: delta and ratio tracking, spectral MIS in RGB, NEE",
               path_tracer_params()},
    [](const ParamDict& params, const IntegratorContext&) -> std::shared_ptr<Integrator> {
      PathSettings s = read_path_settings(params);
      return std::make_shared<VolPathIntegrator>(s.max_depth, s.light_sampler, s.regularize);
    });

}  // namespace
}  // namespace entropic
