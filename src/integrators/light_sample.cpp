#include "integrators/light_sample.h"

namespace entropic {

std::optional<ChosenLightSample> choose_light_sample(const LightSampler& lights,
                                                     const LightSampleContext& ctx,
                                                     Sampler& sampler, LightChoice choice) {
  float ul = sampler.get_1d();
  Point2 u = sampler.get_2d();
  auto sampled = choice == LightChoice::ForPoint ? lights.sample(ctx, ul) : lights.sample(ul);
  if (!sampled) return std::nullopt;
  auto ls = sampled->light->sample_li(ctx, u);
  if (!ls || ls->L.is_black() || ls->pdf == 0) return std::nullopt;
  return ChosenLightSample{sampled->light, *ls, sampled->pmf * ls->pdf};
}

std::optional<UnoccludedLightSample> sample_one_light(const Scene& scene, const LightSampler& lights,
                                                      const SurfaceInteraction& si, const BSDF& bsdf,
                                                      Sampler& sampler, RayCounters& counters) {
  auto chosen = choose_light_sample(lights, LightSampleContext{si.p, si.n, si.ns}, sampler);
  if (!chosen) return std::nullopt;
  const LightLiSample& ls = chosen->li;
  RGB f = bsdf.f(si.wo, ls.wi) * abs_dot(ls.wi, si.ns);
  if (f.is_black()) return std::nullopt;
  ++counters.shadow_rays;
  if (scene.occluded(si.spawn_ray_to(ls.p_light))) return std::nullopt;
  return UnoccludedLightSample{f * ls.L, ls.wi, chosen->pdf, chosen->light->is_delta()};
}

}  // namespace entropic
