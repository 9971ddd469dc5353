#include "materials/material_params.h"

namespace entropic {

const NamedTextures& textures_of(const MaterialContext& ctx) {
  static const NamedTextures kNone;
  return ctx.textures ? *ctx.textures : kNone;
}

std::vector<ParamSpec> RoughnessParams::param_specs() {
  return {{"roughness", "float texture", "0", "microfacet roughness in both directions"},
          {"uroughness", "float texture", "", "roughness along dpdu (default: roughness)"},
          {"vroughness", "float texture", "", "roughness across dpdu (default: roughness)"},
          {"remaproughness", "bool", "true", "maps roughness to alpha = sqrt(roughness)"}};
}

RoughnessParams::RoughnessParams(const ParamDict& params, const NamedTextures& textures)
    : u_(find_float_texture(params, "uroughness", textures)),
      v_(find_float_texture(params, "vroughness", textures)),
      remap_(params.get_bool("remaproughness", true)) {
  // "roughness" is only read when needed, so a scene that sets all three hears it is unused.
  if (!u_ || !v_) {
    auto both = get_float_texture(params, "roughness", 0, textures);
    if (!u_) u_ = both;
    if (!v_) v_ = both;
  }
}

TrowbridgeReitz RoughnessParams::distribution(const TextureEvalContext& ctx) const {
  float u = std::max(0.0f, u_->evaluate_float(ctx));
  float v = std::max(0.0f, v_->evaluate_float(ctx));
  if (remap_) {
    u = TrowbridgeReitz::roughness_to_alpha(u);
    v = TrowbridgeReitz::roughness_to_alpha(v);
  }
  return TrowbridgeReitz(u, v);
}

ParamSpec eta_param_spec() {
  return {"eta", "float/spectrum", "1.5",
          "index of refraction (a spectrum's green channel: no dispersion)"};
}

float read_eta(const ParamDict& params) {
  const Parameter* p = params.find("eta");
  float eta = p && p->type != ParamType::Float ? params.get_rgb("eta")->g
                                               : params.get_float("eta", 1.5f);
  if (!(eta > 0)) throw_error(p->loc, "eta must be positive, not {}", eta);
  return eta;
}

RGB evaluate_clamped(const Texture& t, const TextureEvalContext& ctx, float lo, float hi) {
  return clamp(t.evaluate(ctx), lo, hi);
}

}  // namespace entropic
