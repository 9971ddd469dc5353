// A material's reflectance as one number per channel, for methods that treat every surface as
// Lambertian: the radiosity integrator, and the diffuse-only scenes its references are path
// traced from (`entropic render --diffuse-only`).
#pragma once

#include <memory>
#include <optional>

#include "core/interaction.h"
#include "core/rgb.h"
#include "core/scratch.h"
#include "materials/material.h"

namespace entropic {

// Lambertian reflection, or no reflection at all (a black diffuse surface), by the flags.
bool is_purely_diffuse(unsigned bsdf_flags);

// The reflectance of `material` at `si` towards `wo` if its BSDF there is Lambertian (flags
// and equal sample weights agree), nullopt otherwise.
std::optional<RGB> lambertian_reflectance(const Material& material, SurfaceInteraction si,
                                          const Vec3& wo, ScratchBuffer& scratch);

// Directional-hemispherical reflectance at `si` for light leaving towards `wo` (normal
// incidence: wo = +-n), reflection only: a Lambertian BSDF's reflectance, any other's mean
// sample weight over 8 x 8 strata.
RGB hemispherical_albedo(const Material& material, SurfaceInteraction si, const Vec3& wo,
                         ScratchBuffer& scratch);

// `material` as a Lambertian surface: a purely diffuse material or one without a BSDF
// (interface) unchanged (textures too),
// any other one diffuse with its hemispherical albedo at normal incidence on a canonical point
// (an untextured approximation of what the radiosity integrator averages per patch).
std::shared_ptr<const Material> diffuse_version(std::shared_ptr<const Material> material);

}  // namespace entropic
