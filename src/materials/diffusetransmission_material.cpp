// "diffusetransmission": Lambertian reflection and transmission.
#include "materials/diffuse_transmission_bxdf.h"
#include "materials/bump_map.h"
#include "materials/material.h"
#include "materials/material_params.h"

namespace entropic {
namespace {

class DiffuseTransmissionMaterial final : public Material {
 public:
  DiffuseTransmissionMaterial(std::shared_ptr<const Texture> reflectance,
                              std::shared_ptr<const Texture> transmittance, float scale)
      : reflectance_(std::move(reflectance)), transmittance_(std::move(transmittance)),
        scale_(scale) {}
  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    TextureEvalContext ctx = texture_eval_context(si);
    RGB r = clamp(reflectance_->evaluate(ctx) * scale_, 0, 1);
    RGB t = clamp(transmittance_->evaluate(ctx) * scale_, 0, 1);
    return BSDF(si.ns, si.dpdu, scratch.alloc<DiffuseTransmissionBxDF>(r, t));
  }

 private:
  std::shared_ptr<const Texture> reflectance_, transmittance_;
  float scale_;
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "diffusetransmission", "Lambertian reflection and Lambertian transmission",
               concat_specs({{"reflectance", "spectrum texture", "0.25 0.25 0.25",
                              "albedo of the reflection"},
                             {"transmittance", "spectrum texture", "0.25 0.25 0.25",
                              "albedo of the transmission"},
                             {"scale", "float", "1",
                              "scales both; the products are clamped to [0, 1]"}},
                            bump_param_specs())},
    [](const ParamDict& params, const MaterialContext& ctx) -> std::shared_ptr<const Material> {
      return with_bump_map(
          params, ctx,
          std::make_shared<DiffuseTransmissionMaterial>(
              get_spectrum_texture(params, "reflectance", RGB(0.25f), textures_of(ctx)),
              get_spectrum_texture(params, "transmittance", RGB(0.25f), textures_of(ctx)),
              params.get_float("scale", 1)));
    });

}  // namespace
}  // namespace entropic
