// "homogeneous": the same coefficients everywhere (pbrt-v4's HomogeneousMedium). Its single
// majorant is sigma_t itself, so delta tracking never meets a null collision.
#include "media/medium.h"
#include "media/medium_params.h"

namespace entropic {
namespace {

class HomogeneousMedium final : public Medium {
 public:
  HomogeneousMedium(const Coefficients& c, const RGB& Le)
      : Medium(c.g), props_{c.sigma_a, c.sigma_s, Le} {}

  bool is_emissive() const override { return !props_.Le.is_black(); }
  MediumProperties at(const Point3&) const override { return props_; }
  void majorants(const Ray&, float tmax, const MajorantVisitor& visit) const override {
    visit(MajorantSegment{0, tmax, props_.sigma_a + props_.sigma_s});
  }

 private:
  MediumProperties props_;
};

const Registrar kRegistrar(
    medium_registry(),
    PluginInfo{"", "homogeneous", "Constant absorption, scattering and emission",
               concat(concat(coefficient_params(), emission_params()),
                      {{"preset", "string", "",
                        "pbrt-v4's measured media by name: not available in entropic (an error)"}})},
    [](const ParamDict& params, const MediumContext&) -> std::shared_ptr<const Medium> {
      if (const Parameter* preset = params.find("preset")) {
        params.get_string("preset", "");
        throw_error(preset->loc,
                    "medium preset '{}' is not available: entropic has no tables of measured "
                    "media; give \"sigma_a\" and \"sigma_s\" instead",
                    preset->strings.empty() ? "" : preset->strings[0]);
      }
      RGB Le = read_medium_Le(params) * params.get_float("Lescale", 1);
      return std::make_shared<HomogeneousMedium>(read_coefficients(params), Le);
    });

}  // namespace
}  // namespace entropic
