// "diffuse": Lambertian reflection.
#include "materials/diffuse_bxdf.h"
#include "materials/bump_map.h"
#include "materials/material.h"
#include "materials/material_params.h"

namespace entropic {
namespace {

class DiffuseMaterial final : public Material {
 public:
  explicit DiffuseMaterial(std::shared_ptr<const Texture> reflectance)
      : reflectance_(std::move(reflectance)) {}
  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    RGB r = evaluate_clamped(*reflectance_, texture_eval_context(si), 0, 1);
    return BSDF(si.ns, si.dpdu, scratch.alloc<DiffuseBxDF>(r));
  }

 private:
  std::shared_ptr<const Texture> reflectance_;
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "diffuse", "Lambertian reflection",
               concat_specs({{"reflectance", "spectrum texture", "0.5 0.5 0.5",
                              "albedo, clamped to [0, 1]"}},
                            bump_param_specs())},
    [](const ParamDict& params, const MaterialContext& ctx) -> std::shared_ptr<const Material> {
      return with_bump_map(params, ctx,
                           std::make_shared<DiffuseMaterial>(get_spectrum_texture(
                               params, "reflectance", RGB(0.5f), textures_of(ctx))));
    });

}  // namespace
}  // namespace entropic
