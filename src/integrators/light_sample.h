// Next-event estimation shared by the path tracers: one light chosen by a light sampler,
// sampled from a surface point and tested for visibility.
#pragma once

#include <optional>

#include "integrators/ray_integrator.h"
#include "lights/light_sampler.h"
#include "materials/bsdf.h"
#include "scene/scene.h"

namespace entropic {

struct ChosenLightSample {
  const Light* light;
  LightLiSample li;
  float pdf;  // of choosing the light and this point on it (solid angle)
};

// How the light is chosen: for the point being lit, or without it (bdpt, whose MIS weights
// compare the choice with that of its light subpaths, which have no point to light).
enum class LightChoice { ForPoint, Global };

// Draws a light and a point on it as seen from `ctx` (one 1D and one 2D sample, always, so
// that dimensions stay aligned); nothing when the light sends nothing there.
std::optional<ChosenLightSample> choose_light_sample(const LightSampler& lights,
                                                     const LightSampleContext& ctx,
                                                     Sampler& sampler,
                                                     LightChoice choice = LightChoice::ForPoint);

struct UnoccludedLightSample {
  RGB f_cos_L;      // BSDF * |cos| * incident radiance: the contribution times light_pdf
  Vec3 wi;          // towards the light
  float light_pdf;  // of choosing the light and this point on it (solid angle)
  bool is_delta;    // a point or directional light, which only light sampling can find
};

// choose_light_sample() from a surface point, then its BSDF and a shadow ray: nothing when
// the light gives no visible contribution.
std::optional<UnoccludedLightSample> sample_one_light(const Scene& scene, const LightSampler& lights,
                                                      const SurfaceInteraction& si, const BSDF& bsdf,
                                                      Sampler& sampler, RayCounters& counters);

}  // namespace entropic
