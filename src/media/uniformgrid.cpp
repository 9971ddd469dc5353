// "uniformgrid": a density grid over a box scaling constant coefficients (pbrt-v4's
// GridMedium), optionally emissive through "Le" or a blackbody "temperature" grid, either
// scaled by "Lescale" (one value or a grid).
#include <optional>

#include "media/box_medium.h"
#include "media/medium_params.h"
#include "media/grid_params.h"

namespace entropic {
namespace {

struct GridEmission {
  RGB Le;  // black when the temperature grid gives the colour
  std::optional<SampledGrid<float>> temperature;
  float temperature_offset = 0, temperature_scale = 1;
  std::optional<SampledGrid<float>> Le_scale_grid;
  float Le_scale = 1;

  bool any() const { return temperature || !Le.is_black(); }
  RGB at(const Point3& u) const {
    float s = Le_scale_grid ? Le_scale_grid->lookup(u) * Le_scale : Le_scale;
    if (!(s > 0)) return RGB(0);
    if (!temperature) return Le * s;
    return temperature_emission(temperature->lookup(u), temperature_offset, temperature_scale) * s;
  }
};

class UniformGridMedium final : public BoxMedium {
 public:
  UniformGridMedium(const Coefficients& c, const Transform& to_world, const Point3& p0,
                    const Point3& p1, SampledGrid<float> density, GridEmission emission)
      : BoxMedium(c.g, to_world, p0, p1,
                  MajorantGrid(16,
                               [&](const Point3& lo, const Point3& hi) {
                                 return (c.sigma_a + c.sigma_s) * density.max_over(lo, hi);
                               })),
        sigma_a_(c.sigma_a),
        sigma_s_(c.sigma_s),
        density_(std::move(density)),
        emission_(std::move(emission)) {}

  bool is_emissive() const override { return emission_.any(); }

 protected:
  MediumProperties at_box(const Point3& u) const override {
    float d = density_.lookup(u);
    return {sigma_a_ * d, sigma_s_ * d, emission_.any() ? emission_.at(u) : RGB(0)};
  }

 private:
  RGB sigma_a_, sigma_s_;
  SampledGrid<float> density_;
  GridEmission emission_;
};

const Registrar kRegistrar(
    medium_registry(),
    PluginInfo{"", "uniformgrid", "Density grid over a box scaling sigma_a and sigma_s",
               concat(concat(coefficient_params(), grid_size_params()),
                      {{"density", "float", "", "nx*ny*nz densities, x fastest (required)"},
                       {"Le", "spectrum", "0 0 0", "emitted radiance (adds sigma_a Le)"},
                       {"Lescale", "float", "1", "one factor for Le, or an nx*ny*nz grid of them"},
                       {"temperature", "float", "",
                        "nx*ny*nz temperatures: blackbody emission instead of Le"},
                       {"temperaturecutoff", "float", "0", "subtracted from temperatures"},
                       {"temperaturescale", "float", "1", "multiplies temperatures after that"}})},
    [](const ParamDict& params, const MediumContext& ctx) -> std::shared_ptr<const Medium> {
      GridSize n = read_grid_size(params);
      auto density = make_grid(params, "density", params.get_floats("density"), n);
      if (!density) throw_error(params.loc(), "a uniformgrid medium needs a \"float density\" grid");
      Point3 p0, p1;
      read_box(params, &p0, &p1);
      GridEmission emission;
      emission.Le = read_medium_Le(params);
      emission.temperature = make_grid(params, "temperature", params.get_floats("temperature"), n);
      if (emission.temperature && params.find("Le"))
        throw_error(params.find("Le")->loc, "give either \"Le\" or \"temperature\", not both");
      emission.temperature_offset = params.get_float("temperaturecutoff", 0);
      emission.temperature_scale = params.get_float("temperaturescale", 1);
      if (params.find("Lescale") && params.find("Lescale")->numbers.size() > 1)
        emission.Le_scale_grid = make_grid(params, "Lescale", params.get_floats("Lescale"), n);
      else
        emission.Le_scale = params.get_float("Lescale", 1);
      return std::make_shared<UniformGridMedium>(read_coefficients(params), ctx.medium_to_world,
                                                 p0, p1, std::move(*density), std::move(emission));
    });

}  // namespace
}  // namespace entropic
