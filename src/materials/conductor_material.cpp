// "conductor": metals, from a complex index of refraction (eta, k) or from an artist-friendly
// normal-incidence "reflectance". entropic renders in RGB: spectral eta and k are converted
// per channel (core/color.h), which keeps their colour but not their full spectral shape.
#include "materials/conductor_bxdf.h"
#include "materials/bump_map.h"
#include "materials/material.h"
#include "materials/material_params.h"

namespace entropic {
namespace {

class ConductorMaterial final : public Material {
 public:
  ConductorMaterial(ConductorIndexParams index, RoughnessParams roughness)
      : index_(std::move(index)), roughness_(std::move(roughness)) {}

  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    TextureEvalContext ctx = texture_eval_context(si);
    RGB eta, k;
    index_.evaluate(ctx, &eta, &k);
    auto* bxdf = scratch.alloc<ConductorBxDF>(roughness_.distribution(ctx), eta, k);
    return BSDF(si.ns, si.dpdu, bxdf);
  }

 private:
  ConductorIndexParams index_;
  RoughnessParams roughness_;
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "conductor", "Metal: Fresnel reflection of a complex index of refraction",
               concat_specs(ConductorIndexParams::param_specs(),
                            concat_specs(RoughnessParams::param_specs(), bump_param_specs()))},
    [](const ParamDict& params, const MaterialContext& ctx) -> std::shared_ptr<const Material> {
      return with_bump_map(params, ctx,
                           std::make_shared<ConductorMaterial>(
                               ConductorIndexParams(params, textures_of(ctx), "conductor"),
                               RoughnessParams(params, textures_of(ctx))));
    });

}  // namespace
}  // namespace entropic
