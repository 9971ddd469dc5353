// "dielectric": glass-like interfaces, smooth or rough.
#include "materials/dielectric_material.h"

#include "materials/bump_map.h"
#include "materials/dielectric_bxdf.h"
#include "materials/material_params.h"

namespace entropic {
namespace {

class DielectricMaterial final : public Material {
 public:
  DielectricMaterial(float eta, RoughnessParams roughness)
      : eta_(eta), roughness_(std::move(roughness)) {}
  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    auto* bxdf =
        scratch.alloc<DielectricBxDF>(eta_, roughness_.distribution(texture_eval_context(si)));
    return BSDF(si.ns, si.dpdu, bxdf);
  }

 private:
  float eta_;
  RoughnessParams roughness_;
};

}  // namespace

std::shared_ptr<const Material> make_dielectric_material(const ParamDict& params,
                                                         const MaterialContext& ctx, float eta) {
  return with_bump_map(params, ctx,
                       std::make_shared<DielectricMaterial>(
                           eta, RoughnessParams(params, textures_of(ctx))));
}

namespace {

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "dielectric", "Dielectric interface: Fresnel reflection and refraction",
               concat_specs(concat_specs({eta_param_spec()}, RoughnessParams::param_specs()),
                            bump_param_specs())},
    [](const ParamDict& params, const MaterialContext& ctx) {
      return make_dielectric_material(params, ctx, read_eta(params));
    });

}  // namespace
}  // namespace entropic
