// Integrators that trace one camera ray per pixel sample and estimate its radiance with Li().
// The image is rendered in 16x16 tiles in parallel with TBB; each pixel belongs to exactly one
// tile and its samples are taken in index order, so the result does not depend on the number
// of threads (bitwise).
#pragma once

#include "core/interaction.h"
#include "core/rgb.h"
#include "core/rng.h"
#include "core/scratch.h"
#include "integrators/integrator.h"
#include "materials/material.h"
#include "samplers/sampler.h"

namespace entropic {

// Ray counts of one thread, summed into RenderStats at the end.
struct RayCounters {
  uint64_t rays = 0;
  uint64_t shadow_rays = 0;
};

// Radiance a pixel may receive. NaN, infinite or negative values come from a bug in some
// plugin; render loops reject them (counted in --stats) so that they cannot poison a pixel.
inline bool is_valid_radiance(const RGB& L) {
  return L.is_finite() && L.r >= 0 && L.g >= 0 && L.b >= 0;
}

// What the camera ray found first, for refinement criteria that look at geometry (the
// thesis' geometry factor g = cos(theta) / r^2, eq. 4.7, and Simmons-Sequin's depth).
struct FirstHit {
  float distance = kInfinity;  // ray length to the first surface; infinite on a miss
  float cos_theta = 0;         // |cos| between its geometric normal and the ray
};

// Fills `first_hit` (if not null) from the first surface along `ray`, then nulls the pointer so
// that later hits of the same path leave it alone.
inline void record_first_hit(FirstHit*& first_hit, const SurfaceInteraction& si, const Ray& ray) {
  if (!first_hit) return;
  float len = length(ray.d);
  first_hit->distance = si.t * len;
  first_hit->cos_theta = abs_dot(si.n, ray.d) / len;
  first_hit = nullptr;
}

// The BSDF at a hit; empty for surfaces without one ("interface"), which rays pass through.
// Stochastic material choices (mix) use a hash of the hit position and direction, so that they
// do not depend on the sampler's dimension order. As pbrt-v4's GetBSDF does, the hit's shading
// normal becomes the BSDF's (bump and normal maps perturb it) for the cosines and light samples
// that follow.
inline BSDF surface_bsdf(SurfaceInteraction& si, ScratchBuffer& scratch) {
  const Material* material = si.material;
  if (!material) return BSDF();
  BSDF bsdf = material->bsdf(si, material->uses_choice() ? hash_float(si.p, si.wo) : 0, scratch);
  if (bsdf) si.ns = bsdf.shading_normal();
  return bsdf;
}

class RayIntegrator : public Integrator {
 public:
  RenderStats render(Scene& scene, const RenderOptions& options) override;

  // Radiance arriving along `ray` (the camera ray of the sampler's current pixel sample).
  // If `first_hit` is not null it receives what the ray hit first.
  virtual RGB Li(const Scene& scene, const Ray& ray, Sampler& sampler, ScratchBuffer& scratch,
                 RayCounters& counters, FirstHit* first_hit) const = 0;

 protected:
  // Called once before the pixels are rendered (for example to build a light sampler).
  virtual void prepare(const Scene& scene) = 0;
};

}  // namespace entropic
