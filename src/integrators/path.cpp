// "path": unidirectional path tracing with next-event estimation, multiple importance
// sampling of lights and BSDFs (power heuristic), and Russian roulette, as in pbrt-v4.
#include <fmt/format.h>

#include <optional>

#include "core/rng.h"
#include "core/sampling.h"
#include "integrators/light_sample.h"
#include "integrators/path_settings.h"
#include "integrators/ray_integrator.h"
#include "lights/light_sampler.h"
#include "scene/scene.h"

namespace entropic {
namespace {

class PathIntegrator final : public RayIntegrator {
 public:
  PathIntegrator(int max_depth, std::string light_sampler, bool regularize)
      : max_depth_(max_depth),
        light_sampler_kind_(std::move(light_sampler)),
        regularize_(regularize) {}

  RGB Li(const Scene& scene, const Ray& camera_ray, Sampler& sampler, ScratchBuffer& scratch,
         RayCounters& counters, FirstHit* first_hit) const override;

 protected:
  void prepare(const Scene& scene) override {
    light_sampler_ = make_light_sampler(light_sampler_kind_, scene.lights);
  }

 private:
  // Direct lighting at a non-specular hit: one light sample, MIS-weighted against the BSDF.
  RGB sample_direct(const Scene& scene, const SurfaceInteraction& si, const BSDF& bsdf,
                    Sampler& sampler, RayCounters& counters) const;

  int max_depth_;
  std::string light_sampler_kind_;
  bool regularize_;
  std::unique_ptr<LightSampler> light_sampler_;
};

RGB PathIntegrator::sample_direct(const Scene& scene, const SurfaceInteraction& si,
                                  const BSDF& bsdf, Sampler& sampler,
                                  RayCounters& counters) const {
  auto ls = sample_one_light(scene, *light_sampler_, si, bsdf, sampler, counters);
  if (!ls) return RGB(0);
  if (ls->is_delta) return ls->f_cos_L / ls->light_pdf;
  float w = power_heuristic(1, ls->light_pdf, 1, bsdf.pdf(si.wo, ls->wi));
  return ls->f_cos_L * (w / ls->light_pdf);
}

RGB PathIntegrator::Li(const Scene& scene, const Ray& camera_ray, Sampler& sampler,
                       ScratchBuffer& scratch, RayCounters& counters, FirstHit* first_hit) const {
  RGB L(0), beta(1);
  Ray ray = camera_ray;
  int depth = 0;
  bool specular_bounce = false, any_non_specular_bounce = false;
  float eta_scale = 1, prev_bsdf_pdf = 0;
  LightSampleContext prev_ctx;

  // MIS weight of emission found by BSDF sampling, against sampling that light directly.
  auto emission_weight = [&](const Light* light, const SurfaceInteraction* hit) {
    if (depth == 0 || specular_bounce) return 1.0f;
    float light_pdf = light_sampler_->pmf(prev_ctx, light) * light->pdf_li(prev_ctx, ray.d, hit);
    return power_heuristic(1, prev_bsdf_pdf, 1, light_pdf);
  };

  for (;;) {
    ++counters.rays;
    std::optional<SurfaceInteraction> si = scene.intersect(ray);
    if (!si) {
      for (const Light* light : scene.infinite_lights) {
        RGB Le = light->Le(ray);
        if (!Le.is_black()) L += beta * Le * emission_weight(light, nullptr);
      }
      break;
    }
    record_first_hit(first_hit, *si, ray);
    if (si->area_light) {
      RGB Le = si->area_light->L(si->p, si->n, si->uv, si->wo);
      if (!Le.is_black()) L += beta * Le * emission_weight(si->area_light, &*si);
    }

    BSDF bsdf = surface_bsdf(*si, scratch);
    if (!bsdf) {  // "interface": continue the ray as if the surface were not there
      ray = si->spawn_ray(ray.d);
      continue;
    }
    if (depth++ == max_depth_) break;
    if (regularize_ && any_non_specular_bounce) bsdf.regularize();

    if (!bsdf.is_specular_only()) L += beta * sample_direct(scene, *si, bsdf, sampler, counters);

    float uc = sampler.get_1d();
    Point2 u = sampler.get_2d();
    auto bs = bsdf.sample_f(si->wo, uc, u);
    if (!bs) break;
    beta *= bs->f * (abs_dot(bs->wi, si->ns) / bs->pdf);
    prev_bsdf_pdf = bs->pdf_is_proportional ? bsdf.pdf(si->wo, bs->wi) : bs->pdf;
    specular_bounce = bs->is_specular();
    any_non_specular_bounce |= !specular_bounce;
    if (bs->is_transmission()) eta_scale *= sqr(bs->eta);
    prev_ctx = LightSampleContext{si->p, si->n, si->ns};
    ray = si->spawn_ray(bs->wi);

    // Russian roulette on the throughput without the radiance scaling of refraction.
    if (!survives_russian_roulette(beta * eta_scale, depth, sampler, beta)) break;
    if (beta.is_black()) break;
  }
  return L;
}

const Registrar kRegistrar(
    integrator_registry(),
    PluginInfo{"", "path",
               "Path tracing with next-event estimation, MIS and Russian roulette",
               path_tracer_params()},
    [](const ParamDict& params, const IntegratorContext&) -> std::shared_ptr<Integrator> {
      PathSettings s = read_path_settings(params);
      return std::make_shared<PathIntegrator>(s.max_depth, s.light_sampler, s.regularize);
    });

}  // namespace
}  // namespace entropic
