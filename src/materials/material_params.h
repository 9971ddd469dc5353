// Parameter reading and texture evaluation shared by the material plugins.
#pragma once

#include <memory>
#include <vector>

#include "core/interaction.h"
#include "core/param_dict.h"
#include "materials/material.h"
#include "materials/microfacet.h"
#include "textures/texture.h"

namespace entropic {

// The named textures of `ctx`, or an empty table when it has none (materials built in tests).
const NamedTextures& textures_of(const MaterialContext& ctx);

inline TextureEvalContext texture_eval_context(const SurfaceInteraction& si) {
  return {si.p, si.n, si.uv};
}

// pbrt-v4's microfacet roughness parameters: "uroughness" and "vroughness" (each defaulting to
// "roughness", default 0) and "remaproughness". Layered materials name one set per layer with
// a prefix ("interface.roughness", "conductor.roughness") and share "remaproughness".
class RoughnessParams {
 public:
  // The three roughness parameters of each prefix, then "remaproughness".
  static std::vector<ParamSpec> param_specs(const std::vector<std::string>& prefixes = {""});
  RoughnessParams(const ParamDict& params, const NamedTextures& textures,
                  const std::string& prefix = "");
  TrowbridgeReitz distribution(const TextureEvalContext& ctx) const;

 private:
  std::shared_ptr<const Texture> u_, v_;
  bool remap_ = true;
};

// pbrt-v4's "eta" of dielectric interfaces: a float, or a spectrum (named, e.g. "glass-BK7", or
// sampled). entropic renders in RGB, so a spectrum's green channel is used and dispersion is
// not modelled. Default 1.5 (subsurface: 1.33); must be positive. `name` is "eta" or
// "interface.eta".
ParamSpec eta_param_spec(const std::string& name = "eta", float def = 1.5f);
float read_eta(const ParamDict& params, const std::string& name = "eta", float def = 1.5f);

// pbrt-v4's conductor index: spectra "<prefix>eta" and "<prefix>k" (default copper), or a
// normal-incidence "reflectance" instead of both.
class ConductorIndexParams {
 public:
  static std::vector<ParamSpec> param_specs(const std::string& prefix = "");
  // `material` names the material in errors.
  ConductorIndexParams(const ParamDict& params, const NamedTextures& textures,
                       const std::string& material, const std::string& prefix = "");
  // eta and k at ctx; a reflectance r gives eta = 1 and k = 2 sqrt(r) / sqrt(1 - r), which
  // reflect exactly r at normal incidence.
  void evaluate(const TextureEvalContext& ctx, RGB* eta, RGB* k) const;

 private:
  std::shared_ptr<const Texture> eta_, k_, reflectance_;  // eta and k, or reflectance
};

// Evaluates `t` at `ctx` clamped to [lo, hi] per channel.
RGB evaluate_clamped(const Texture& t, const TextureEvalContext& ctx, float lo, float hi);

}  // namespace entropic
