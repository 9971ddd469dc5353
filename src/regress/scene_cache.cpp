#include "regress/scene_cache.h"

#include <algorithm>

#include "builder/build.h"
#include "parser/scene_builder.h"
#include "scene/scene.h"

namespace entropic {

const SceneDescription& SceneCache::get(const std::string& path) {
  auto it = scenes_.find(path);
  if (it == scenes_.end()) {
    std::variant<SceneDescription, std::string> entry;
    try {
      entry = read_scene_file(path);
    } catch (const std::exception& e) {
      entry = std::string(e.what());
    }
    it = scenes_.emplace(path, std::move(entry)).first;
  }
  if (const std::string* error = std::get_if<std::string>(&it->second))
    throw std::runtime_error(*error);
  return std::get<SceneDescription>(it->second);
}

RenderedImage render_in_memory(const SceneDescription& description, const SceneOverrides& overrides,
                               ProgressShare progress) {
  SceneDescription d = description;
  apply_overrides(d, overrides);
  BuiltScene built = build_scene(d);
  RenderOptions options;
  options.quiet = true;  // the suite shows its own progress
  options.progress = progress;
  RenderedImage result;
  result.stats = built.integrator->render(built.scene, options);
  result.image = built.scene.film->image();
  result.adaptive = built.scene.sampler->adaptive() != nullptr;
  return result;
}

long long progress_weight(SceneCache& scenes, const std::string& scene,
                          const SceneOverrides& overrides) {
  try {
    SceneDescription d = scenes.get(scene);
    apply_overrides(d, overrides);
    const double w = d.film.params.get_int("xresolution", 1280);
    const double h = d.film.params.get_int("yresolution", 720);
    return std::max(1LL, (long long)(w * h * std::max(1, requested_spp(d))));
  } catch (const std::exception&) {
    return 1;
  }
}

}  // namespace entropic
