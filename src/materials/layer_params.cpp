#include "materials/layer_params.h"

#include <limits>

#include "materials/material_params.h"

namespace entropic {

namespace {

int read_positive_int(const ParamDict& params, const std::string& name, int def) {
  int v = params.get_int(name, def);
  if (v < 1) throw_error(params.find(name)->loc, "{} must be at least 1, not {}", name, v);
  return v;
}

}  // namespace

std::vector<ParamSpec> LayerParams::param_specs() {
  return {{"thickness", "float texture", "0.01",
           "coating thickness, in mean free paths of its medium"},
          {"g", "float texture", "0", "medium's Henyey-Greenstein asymmetry"},
          {"albedo", "spectrum texture", "0 0 0", "medium's scattering albedo (0: no medium)"},
          {"maxdepth", "integer", "10", "scattering events per walk"},
          {"nsamples", "integer", "1", "random walks per evaluation"}};
}

LayerParams::LayerParams(const ParamDict& params, const NamedTextures& textures)
    : thickness_(get_float_texture(params, "thickness", 0.01f, textures)),
      g_(get_float_texture(params, "g", 0, textures)),
      albedo_(get_spectrum_texture(params, "albedo", RGB(0), textures)),
      max_depth_(read_positive_int(params, "maxdepth", 10)),
      samples_(read_positive_int(params, "nsamples", 1)) {}

LayerSettings LayerParams::settings(const TextureEvalContext& ctx) const {
  LayerSettings layer;
  layer.thickness =
      std::max(thickness_->evaluate_float(ctx), std::numeric_limits<float>::min());
  layer.albedo = evaluate_clamped(*albedo_, ctx, 0, 1);
  layer.g = std::clamp(g_->evaluate_float(ctx), -1.0f, 1.0f);
  layer.max_depth = max_depth_;
  layer.samples = samples_;
  return layer;
}

}  // namespace entropic
