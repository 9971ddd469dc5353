// "thindielectric": a thin dielectric slab, reflecting and transmitting without refraction.
#include "materials/material.h"
#include "materials/material_params.h"
#include "materials/thin_dielectric_bxdf.h"

namespace entropic {
namespace {

class ThinDielectricMaterial final : public Material {
 public:
  explicit ThinDielectricMaterial(float eta) : eta_(eta) {}
  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    return BSDF(si.ns, si.dpdu, scratch.alloc<ThinDielectricBxDF>(eta_));
  }

 private:
  float eta_;
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "thindielectric",
               "Thin dielectric slab: specular reflection and straight-through transmission",
               {eta_param_spec()}},
    [](const ParamDict& params, const MaterialContext&) -> std::shared_ptr<const Material> {
      return std::make_shared<ThinDielectricMaterial>(read_eta(params));
    });

}  // namespace
}  // namespace entropic
