// The "dielectric" material, for plugins that are a dielectric boundary and more
// ("subsurface": the same surface around an interior medium).
#pragma once

#include <memory>

#include "core/param_dict.h"
#include "materials/material.h"

namespace entropic {

// A dielectric interface of index `eta` (inside over outside) with the roughness parameters
// and bump or normal map of `params`.
std::shared_ptr<const Material> make_dielectric_material(const ParamDict& params,
                                                         const MaterialContext& ctx, float eta);

}  // namespace entropic
