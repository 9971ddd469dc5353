// "homogeneous": the same coefficients everywhere (pbrt-v4's HomogeneousMedium), given or
// a measured medium by name ("preset"). Its single majorant is sigma_t itself, so delta
// tracking never meets a null collision.
#include "media/homogeneous.h"

#include "media/measured_media.h"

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

}  // namespace

std::shared_ptr<const Medium> make_homogeneous_medium(const Coefficients& c, const RGB& Le) {
  return std::make_shared<HomogeneousMedium>(c, Le);
}

namespace {

// A measured medium by name: its coefficients replace sigma_a and sigma_s (giving those too
// is an error: they would not be used); "scale" converts from its mm^-1, and "g" applies.
Coefficients preset_coefficients(const ParamDict& params) {
  std::string name = params.get_string("preset", "");
  const MeasuredMedium* m = find_measured_medium(name);
  if (!m)
    throw_error(params.find("preset")->loc, "unknown medium preset '{}'; available: {}", name,
                measured_medium_names());
  float scale = params.get_float("scale", 1);
  return {m->sigma_a * scale, m->sigma_s * scale, read_g(params)};
}

const Registrar kRegistrar(
    medium_registry(),
    PluginInfo{"", "homogeneous", "Constant absorption, scattering and emission",
               concat(concat(coefficient_params(), emission_params()),
                      {{"preset", "string", "",
                        "a measured medium by name (Jensen et al. 2001, Narasimhan et al. "
                        "2006; coefficients in mm^-1, times \"scale\")"}})},
    [](const ParamDict& params, const MediumContext&) -> std::shared_ptr<const Medium> {
      Coefficients c =
          params.find("preset") ? preset_coefficients(params) : read_coefficients(params);
      RGB Le = read_medium_Le(params) * params.get_float("Lescale", 1);
      return make_homogeneous_medium(c, Le);
    });

}  // namespace
}  // namespace entropic
