// "mix": picks one of two named materials per hit, the second with probability "amount"
// (pbrt-v4 chooses stochastically rather than blending BSDFs).
#include "materials/material.h"
#include "materials/material_params.h"

namespace entropic {
namespace {

class MixMaterial final : public Material {
 public:
  MixMaterial(std::shared_ptr<const Material> first, std::shared_ptr<const Material> second,
              std::shared_ptr<const Texture> amount)
      : Material(true),
        first_(std::move(first)),
        second_(std::move(second)),
        amount_(std::move(amount)) {}

  BSDF bsdf(const SurfaceInteraction& si, float u, ScratchBuffer& scratch) const override {
    float amount = amount_->evaluate_float(texture_eval_context(si));
    if (amount <= 0) return first_->bsdf(si, u, scratch);
    if (amount >= 1) return second_->bsdf(si, u, scratch);
    // Rescale u within the chosen interval so that nested mixes get a fresh uniform value.
    if (u < amount) return second_->bsdf(si, u / amount, scratch);
    return first_->bsdf(si, std::min((u - amount) / (1 - amount), kOneMinusEpsilon), scratch);
  }

 private:
  std::shared_ptr<const Material> first_, second_;
  std::shared_ptr<const Texture> amount_;
};

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{"", "mix", "One of two named materials per hit, chosen at random",
               {{"materials", "string", "", "the two material names"},
                {"amount", "float texture", "0.5", "probability of the second material"}}},
    [](const ParamDict& params, const MaterialContext& ctx) -> std::shared_ptr<const Material> {
      std::vector<std::string> names = params.get_strings("materials");
      const Parameter* p = params.find("materials");
      if (names.size() != 2)
        throw_error(p ? p->loc : params.loc(), "mix needs \"string materials\" with two names{}",
                    p ? fmt::format(", not {}", names.size()) : "");
      if (!ctx.named_material)
        throw_error(p->loc, "mix materials need named materials, which are not available here");
      auto first = ctx.named_material(names[0], p->loc);
      auto second = ctx.named_material(names[1], p->loc);
      // A per-hit choice cannot choose what fills the whole shape.
      for (const auto& [name, m] : {std::pair{names[0], first}, std::pair{names[1], second}})
        if (m->interior())
          throw_error(p->loc, "mix cannot use '{}': a \"subsurface\" material fills its shape "
                      "with a medium, which cannot be chosen per hit", name);
      return std::make_shared<MixMaterial>(
          std::move(first), std::move(second),
          get_float_texture(params, "amount", 0.5f, textures_of(ctx)));
    });

}  // namespace
}  // namespace entropic
