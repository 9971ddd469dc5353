// "coateddiffuse": a diffuse base under a dielectric coating, simulated stochastically
// (materials/layered_bxdf.h).
#include "materials/bump_map.h"
#include "materials/layer_params.h"
#include "materials/layered_bxdf.h"
#include "materials/material.h"
#include "materials/material_params.h"

namespace entropic {
namespace {

class CoatedDiffuseMaterial final : public Material {
 public:
  CoatedDiffuseMaterial(std::shared_ptr<const Texture> reflectance, LayerParams layer,
                        RoughnessParams roughness, float eta)
      : reflectance_(std::move(reflectance)), layer_(std::move(layer)),
        roughness_(std::move(roughness)), eta_(eta) {}

  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    TextureEvalContext ctx = texture_eval_context(si);
    DielectricBxDF top(eta_, roughness_.distribution(ctx));
    DiffuseBxDF bottom(evaluate_clamped(*reflectance_, ctx, 0, 1));
    return BSDF(si.ns, si.dpdu,
                scratch.alloc<CoatedDiffuseBxDF>(top, bottom, layer_.settings(ctx)));
  }

 private:
  std::shared_ptr<const Texture> reflectance_;
  LayerParams layer_;
  RoughnessParams roughness_;
  float eta_;
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "coateddiffuse", "Diffuse base under a dielectric coating (layered BSDF)",
               concat_specs(concat_specs({{"reflectance", "spectrum texture", "0.5 0.5 0.5",
                                           "base albedo"},
                                          eta_param_spec()},
                                         LayerParams::param_specs()),
                            concat_specs(RoughnessParams::param_specs(), bump_param_specs()))},
    [](const ParamDict& params, const MaterialContext& ctx) -> std::shared_ptr<const Material> {
      const NamedTextures& named = textures_of(ctx);
      return with_bump_map(
          params, ctx,
          std::make_shared<CoatedDiffuseMaterial>(
              get_spectrum_texture(params, "reflectance", RGB(0.5f), named),
              LayerParams(params, named), RoughnessParams(params, named), read_eta(params)));
    });

}  // namespace
}  // namespace entropic
