// pbrt-v4's bump and normal maps: the materials that take "displacement" or "normalmap" tilt
// their shading frame before building the BSDF.
#pragma once

#include <memory>
#include <vector>

#include "core/interaction.h"
#include "core/param_dict.h"
#include "materials/material.h"
#include "textures/texture.h"

namespace entropic {

// The perturbed shading tangents; the perturbed normal is their cross product.
struct ShadingTangents {
  Vec3 dpdu, dpdv;
};

// pbrt-v4's BumpMap: the surface displaced by d(u, v) along the shading normal has
// dp'/du = dp/du + (dd/du) ns + d dn/du (and likewise in v). The derivatives of d are forward
// differences over du = dv = 0.0005 (pbrt-v4's step when there are no ray differentials, which
// entropic does not track).
ShadingTangents bump_map(const Texture& displacement, const SurfaceInteraction& si);
// pbrt-v4's NormalMap: the texel (an RGB in [0, 1], at (u, 1 - v) of the image) is the normal
// 2 rgb - 1 in the tangent frame of (dpdu, ns); the tangents keep their lengths.
ShadingTangents normal_map(const Texture& normal_map, const SurfaceInteraction& si);
// pbrt-v4's SetShadingGeometry: ns = dpdu x dpdv, normalised and turned into the geometric
// normal's hemisphere; si is left alone if the tangents are parallel.
void set_shading_tangents(SurfaceInteraction* si, const ShadingTangents& tangents);

// The parameters of every material that pbrt-v4 lets be bump or normal mapped.
std::vector<ParamSpec> bump_param_specs();
// `material` with the bump or normal map its parameters ask for (a normal map wins over a
// displacement, with a warning, as in pbrt-v4's GetBSDF); `material` itself without either.
std::shared_ptr<const Material> with_bump_map(const ParamDict& params, const MaterialContext& ctx,
                                              std::shared_ptr<const Material> material);

}  // namespace entropic
