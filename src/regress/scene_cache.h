// Scenes of a suite, each parsed once however many cases render it, and the in-memory render
// that the cases and --update-references share.
#pragma once

#include <map>
#include <string>
#include <variant>

#include "builder/overrides.h"
#include "image/image.h"
#include "integrators/integrator.h"
#include "parser/scene_description.h"

namespace entropic {

class SceneCache {
 public:
  // The parsed scene; throws the error its parse threw (the same message for every case).
  const SceneDescription& get(const std::string& path);

 private:
  std::map<std::string, std::variant<SceneDescription, std::string>> scenes_;
};

struct RenderedImage {
  Image image;  // the film's image: R, G, B with the exposure, then any extra channels ("spp")
  RenderStats stats;
  bool adaptive = false;  // the sampler was adaptive
};

// Applies `overrides` to a copy of `description`, builds and renders it without a progress line
// of its own (its pixels move `progress`). Throws SceneError for settings the scene rejects.
RenderedImage render_in_memory(const SceneDescription& description, const SceneOverrides& overrides,
                               ProgressShare progress = {});

// The pixel-samples a render of `scene` with `overrides` asks for (width x height x spp; 1 spp
// for an adaptive sampler refining to a threshold), for weighting progress; 1 for a scene or
// settings that fail, which the render then reports.
long long progress_weight(SceneCache& scenes, const std::string& scene,
                          const SceneOverrides& overrides);

}  // namespace entropic
