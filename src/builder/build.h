// Creates every plugin of a parsed scene, in pbrt-v4's order (textures, materials, shapes and
// area lights, lights, accelerator, filter, film, camera, sampler, integrator).
#pragma once

#include <memory>

#include "integrators/integrator.h"
#include "parser/scene_description.h"
#include "scene/scene.h"

namespace entropic {

// pbrt-v4's defaults for directives a scene leaves out ("volpath", pbrt-v4's default
// integrator, is an alias of "path"). The command-line overrides need them too.
inline constexpr const char* kDefaultSampler = "zsobol";
inline constexpr const char* kDefaultIntegrator = "path";

struct BuiltScene {
  Scene scene;
  std::shared_ptr<Integrator> integrator;
};

// Throws SceneError for anything wrong with the description (unknown plugins, parameters,
// undefined names), pointing at the responsible directive or parameter.
BuiltScene build_scene(const SceneDescription& description);

}  // namespace entropic
