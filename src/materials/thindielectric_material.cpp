// "thindielectric": a thin dielectric slab, reflecting and transmitting without refraction.
#include "materials/bump_map.h"
#include "materials/material.h"
#include "materials/material_params.h"
#include "materials/thin_dielectric_bxdf.h"

namespace entropic {
namespace {

class ThinDielectricMaterial final : public Material {
 public:
  ThinDielectricMaterial(float eta, std::shared_ptr<const Texture> reflection_tint,
                         std::shared_ptr<const Texture> transmission_tint)
      : eta_(eta), reflection_tint_(std::move(reflection_tint)),
        transmission_tint_(std::move(transmission_tint)) {}
  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    TextureEvalContext ctx = texture_eval_context(si);
    return BSDF(si.ns, si.dpdu,
                scratch.alloc<ThinDielectricBxDF>(eta_, evaluate_clamped(*reflection_tint_, ctx, 0, 1),
                                                  evaluate_clamped(*transmission_tint_, ctx, 0, 1)));
  }

 private:
  float eta_;
  std::shared_ptr<const Texture> reflection_tint_, transmission_tint_;
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "thindielectric",
               "Thin dielectric slab: specular reflection and straight-through transmission",
               concat_specs(
                   {eta_param_spec(),
                    // Not in pbrt-v4 (its slab is grey): MGF's coloured panes need them.
                    {"reflectance", "spectrum texture", "1 1 1",
                     "entropic extension: tint of the reflected light, clamped to [0, 1]"},
                    {"transmittance", "spectrum texture", "1 1 1",
                     "entropic extension: tint of the transmitted light, clamped to [0, 1]"}},
                   bump_param_specs())},
    [](const ParamDict& params, const MaterialContext& ctx) -> std::shared_ptr<const Material> {
      return with_bump_map(
          params, ctx,
          std::make_shared<ThinDielectricMaterial>(
              read_eta(params),
              get_spectrum_texture(params, "reflectance", RGB(1), textures_of(ctx)),
              get_spectrum_texture(params, "transmittance", RGB(1), textures_of(ctx))));
    });

}  // namespace
}  // namespace entropic
