// "coatedconductor": a metal under a dielectric coating, simulated stochastically
// (materials/layered_bxdf.h). As in pbrt-v4, the metal's eta and k are relative to the
// coating, so they are divided by "interface.eta".
#include "materials/bump_map.h"
#include "materials/layer_params.h"
#include "materials/layered_bxdf.h"
#include "materials/material.h"
#include "materials/material_params.h"

namespace entropic {
namespace {

class CoatedConductorMaterial final : public Material {
 public:
  CoatedConductorMaterial(ConductorIndexParams conductor, RoughnessParams conductor_roughness,
                          LayerParams layer, RoughnessParams interface_roughness,
                          float interface_eta)
      : conductor_(std::move(conductor)), conductor_roughness_(std::move(conductor_roughness)),
        layer_(std::move(layer)), interface_roughness_(std::move(interface_roughness)),
        interface_eta_(interface_eta) {}

  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    TextureEvalContext ctx = texture_eval_context(si);
    RGB eta, k;
    conductor_.evaluate(ctx, &eta, &k);
    DielectricBxDF top(interface_eta_, interface_roughness_.distribution(ctx));
    ConductorBxDF bottom(conductor_roughness_.distribution(ctx), eta / interface_eta_,
                         k / interface_eta_);
    return BSDF(si.ns, si.dpdu,
                scratch.alloc<CoatedConductorBxDF>(top, bottom, layer_.settings(ctx)));
  }

 private:
  ConductorIndexParams conductor_;
  RoughnessParams conductor_roughness_;
  LayerParams layer_;
  RoughnessParams interface_roughness_;
  float interface_eta_;
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "coatedconductor", "Metal under a dielectric coating (layered BSDF)",
               concat_specs(
                   concat_specs(concat_specs({eta_param_spec("interface.eta")},
                                             ConductorIndexParams::param_specs("conductor.")),
                                LayerParams::param_specs()),
                   concat_specs(RoughnessParams::param_specs({"interface.", "conductor."}),
                                bump_param_specs()))},
    [](const ParamDict& params, const MaterialContext& ctx) -> std::shared_ptr<const Material> {
      const NamedTextures& named = textures_of(ctx);
      return with_bump_map(
          params, ctx,
          std::make_shared<CoatedConductorMaterial>(
              ConductorIndexParams(params, named, "coatedconductor", "conductor."),
              RoughnessParams(params, named, "conductor."), LayerParams(params, named),
              RoughnessParams(params, named, "interface."),
              read_eta(params, "interface.eta")));
    });

}  // namespace
}  // namespace entropic
