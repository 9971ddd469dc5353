#include "materials/material_params.h"

#include "core/color.h"

namespace entropic {

const NamedTextures& textures_of(const MaterialContext& ctx) {
  static const NamedTextures kNone;
  return ctx.textures ? *ctx.textures : kNone;
}

std::vector<ParamSpec> RoughnessParams::param_specs(const std::vector<std::string>& prefixes) {
  std::vector<ParamSpec> specs;
  for (const std::string& p : prefixes) {
    specs.push_back({p + "roughness", "float texture", "0", "microfacet roughness in both directions"});
    specs.push_back({p + "uroughness", "float texture", "",
                     "roughness along dpdu (default: " + p + "roughness)"});
    specs.push_back({p + "vroughness", "float texture", "",
                     "roughness across dpdu (default: " + p + "roughness)"});
  }
  specs.push_back({"remaproughness", "bool", "true", "maps roughness to alpha = sqrt(roughness)"});
  return specs;
}

RoughnessParams::RoughnessParams(const ParamDict& params, const NamedTextures& textures,
                                 const std::string& prefix)
    : u_(find_float_texture(params, prefix + "uroughness", textures)),
      v_(find_float_texture(params, prefix + "vroughness", textures)),
      remap_(params.get_bool("remaproughness", true)) {
  // "roughness" is only read when needed, so a scene that sets all three hears it is unused.
  if (!u_ || !v_) {
    auto both = get_float_texture(params, prefix + "roughness", 0, textures);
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

ParamSpec eta_param_spec(const std::string& name, float def) {
  return {name, "float/spectrum", fmt::format("{}", def),
          "index of refraction (a spectrum's green channel: no dispersion)"};
}

float read_eta(const ParamDict& params, const std::string& name, float def) {
  const Parameter* p = params.find(name);
  float eta = p && p->type != ParamType::Float ? params.get_rgb(name)->g
                                               : params.get_float(name, def);
  if (!(eta > 0)) throw_error(p->loc, "{} must be positive, not {}", name, eta);
  return eta;
}

std::vector<ParamSpec> ConductorIndexParams::param_specs(const std::string& prefix) {
  return {{prefix + "eta", "spectrum texture", "metal-Cu-eta", "real part of the IOR"},
          {prefix + "k", "spectrum texture", "metal-Cu-k", "imaginary part"},
          {"reflectance", "spectrum texture", "",
           "normal-incidence reflectance, instead of " + prefix + "eta and " + prefix + "k"}};
}

ConductorIndexParams::ConductorIndexParams(const ParamDict& params, const NamedTextures& textures,
                                           const std::string& material, const std::string& prefix)
    : eta_(find_spectrum_texture(params, prefix + "eta", textures)),
      k_(find_spectrum_texture(params, prefix + "k", textures)),
      reflectance_(find_spectrum_texture(params, "reflectance", textures)) {
  if (reflectance_ && (eta_ || k_))
    throw_error(params.find("reflectance")->loc,
                "{} takes either \"reflectance\" or \"{}eta\" and \"{}k\", not both",
                material, prefix, prefix);
  if (reflectance_) return;
  auto named = [](const char* name) {
    return std::make_shared<ConstantTexture>(*named_spectrum_rgb(name));
  };
  if (!eta_) eta_ = named("metal-Cu-eta");
  if (!k_) k_ = named("metal-Cu-k");
}

void ConductorIndexParams::evaluate(const TextureEvalContext& ctx, RGB* eta, RGB* k) const {
  if (reflectance_) {
    RGB r = evaluate_clamped(*reflectance_, ctx, 0, 0.9999f);
    *eta = RGB(1);
    *k = sqrt(r) * 2 / sqrt(RGB(1) - r);
  } else {
    *eta = eta_->evaluate(ctx);
    *k = k_->evaluate(ctx);
  }
}

RGB evaluate_clamped(const Texture& t, const TextureEvalContext& ctx, float lo, float hi) {
  return clamp(t.evaluate(ctx), lo, hi);
}

}  // namespace entropic
