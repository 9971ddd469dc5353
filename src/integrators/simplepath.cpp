// "simplepath": pbrt-v4's path tracer without multiple importance sampling or Russian
// roulette, for checking the full one: with "samplelights", every non-specular hit samples one
// light chosen uniformly and emission is counted only where no light sampling covered it (the
// camera ray and specular bounces); with "samplebsdf" false, directions are uniform on the sphere.
#include "core/sampling.h"
#include "integrators/light_sample.h"
#include "integrators/ray_integrator.h"
#include "lights/light_sampler.h"
#include "scene/scene.h"

namespace entropic {
namespace {

class SimplePathIntegrator final : public RayIntegrator {
 public:
  SimplePathIntegrator(int max_depth, bool sample_lights, bool sample_bsdf)
      : max_depth_(max_depth), sample_lights_(sample_lights), sample_bsdf_(sample_bsdf) {}

  RGB Li(const Scene& scene, const Ray& camera_ray, Sampler& sampler, ScratchBuffer& scratch,
         RayCounters& counters, FirstHit* first_hit) const override;

 protected:
  void prepare(const Scene& scene) override {
    light_sampler_ = make_light_sampler("uniform", scene.lights);
  }

 private:
  int max_depth_;
  bool sample_lights_, sample_bsdf_;
  std::unique_ptr<LightSampler> light_sampler_;
};

RGB SimplePathIntegrator::Li(const Scene& scene, const Ray& camera_ray, Sampler& sampler,
                             ScratchBuffer& scratch, RayCounters& counters,
                             FirstHit* first_hit) const {
  RGB L(0), beta(1);
  Ray ray = camera_ray;
  bool specular_bounce = true;  // the camera ray: nothing sampled its emission
  for (int depth = 0;;) {
    ++counters.rays;
    auto si = scene.intersect(ray);
    bool count_emission = !sample_lights_ || specular_bounce;
    if (!si) {
      if (count_emission)
        for (const Light* light : scene.infinite_lights) L += beta * light->Le(ray);
      return L;
    }
    record_first_hit(first_hit, *si, ray);
    if (count_emission && si->area_light)
      L += beta * si->area_light->L(si->p, si->n, si->uv, si->wo);
    BSDF bsdf = surface_bsdf(*si, scratch);
    if (!bsdf) {
      ray = si->spawn_ray(ray.d);
      continue;
    }
    if (depth++ == max_depth_) return L;
    if (sample_lights_ && !bsdf.is_specular_only())
      if (auto ls = sample_one_light(scene, *light_sampler_, *si, bsdf, sampler, counters))
        L += beta * ls->f_cos_L / ls->light_pdf;  // no MIS weight

    Vec3 wi;
    if (sample_bsdf_) {
      float uc = sampler.get_1d();
      auto bs = bsdf.sample_f(si->wo, uc, sampler.get_2d());
      if (!bs) return L;
      beta *= bs->f * (abs_dot(bs->wi, si->ns) / bs->pdf);
      specular_bounce = bs->is_specular();
      wi = bs->wi;
    } else {
      wi = sample_uniform_sphere(sampler.get_2d());
      beta *= bsdf.f(si->wo, wi) * (abs_dot(wi, si->ns) / uniform_sphere_pdf());
      specular_bounce = false;
    }
    if (beta.is_black()) return L;
    ray = si->spawn_ray(wi);
  }
}

const Registrar kRegistrar(
    integrator_registry(),
    PluginInfo{"", "simplepath",
               "Path tracing without MIS or Russian roulette (a reference for \"path\")",
               {{"maxdepth", "integer", "5", "maximum number of scattering events"},
                {"samplelights", "bool", "true",
                 "sample a uniformly chosen light at each non-specular hit"},
                {"samplebsdf", "bool", "true",
                 "sample directions from the BSDF (otherwise uniformly on the sphere)"}}},
    [](const ParamDict& params, const IntegratorContext&) -> std::shared_ptr<Integrator> {
      int max_depth = params.get_int("maxdepth", 5);
      if (max_depth < 0) throw_error(params.find("maxdepth")->loc, "'maxdepth' must be >= 0");
      return std::make_shared<SimplePathIntegrator>(max_depth, params.get_bool("samplelights", true),
                                                    params.get_bool("samplebsdf", true));
    });

}  // namespace
}  // namespace entropic
