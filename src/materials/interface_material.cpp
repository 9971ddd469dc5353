// "interface": marks a boundary between participating media with no surface scattering; hits
// get an empty BSDF and rays continue through.
#include "materials/material.h"

namespace entropic {
namespace {

class InterfaceMaterial final : public Material {
 public:
  BSDF bsdf(const SurfaceInteraction&, float, ScratchBuffer&) const override { return {}; }
  bool has_bsdf() const override { return false; }
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "interface", "No surface: the ray passes through (media boundaries)", {}},
    [](const ParamDict&, const MaterialContext&) -> std::shared_ptr<const Material> {
      return std::make_shared<InterfaceMaterial>();
    });

}  // namespace
}  // namespace entropic
