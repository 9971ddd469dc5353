// Creates every plugin of a parsed scene, in pbrt-v4's order (textures, materials, shapes and
// area lights, lights, accelerator, filter, film, camera, sampler, integrator).
#pragma once

#include <memory>

#include "integrators/integrator.h"
#include "parser/scene_description.h"
#include "scene/scene.h"

namespace entropic {

// pbrt-v4's defaults for directives a scene leaves out. The command-line overrides need them
// too. pbrt-v4's default integrator is "volpath"; entropic keeps "path" for scenes without
// participating media (volpath weighs light and BSDF samples with another MIS heuristic, so
// their images would change within noise) and picks "volpath" for those with media.
inline constexpr const char* kDefaultSampler = "zsobol";
inline constexpr const char* kDefaultIntegrator = "path";
inline constexpr const char* kDefaultMediaIntegrator = "volpath";

struct BuiltScene {
  Scene scene;
  std::shared_ptr<Integrator> integrator;
};

// Throws SceneError for anything wrong with the description (unknown plugins, parameters,
// undefined names), pointing at the responsible directive or parameter.
BuiltScene build_scene(const SceneDescription& description);

}  // namespace entropic
