// A material's reflectance as one number per channel, for methods that treat every surface as
// Lambertian: the radiosity integrator, and the diffuse-only scenes its references are path
// traced from (`entropic render --diffuse-only`).
#pragma once

#include <memory>

#include "core/interaction.h"
#include "core/rgb.h"
#include "core/scratch.h"
#include "materials/material.h"

namespace entropic {

// Lambertian reflection, or no reflection at all (a black diffuse surface).
bool is_purely_diffuse(unsigned bsdf_flags);

// Directional-hemispherical reflectance at `si` for light leaving towards `wo` (normal
// incidence: wo = +-n), reflection only, by stratified BSDF sampling. A Lambertian BSDF weighs
// every sample its reflectance (up to rounding), so one sample gives a purely diffuse surface
// its rho.
RGB hemispherical_albedo(const Material& material, SurfaceInteraction si, const Vec3& wo,
                         ScratchBuffer& scratch);

// `material` as a Lambertian surface: a purely diffuse material unchanged (its textures too),
// any other one diffuse with its hemispherical albedo at normal incidence on a canonical point
// (an untextured approximation of what the radiosity integrator averages per patch).
std::shared_ptr<const Material> diffuse_version(std::shared_ptr<const Material> material);

}  // namespace entropic
