// "rgbgrid": RGB grids of sigma_a, sigma_s and Le over a box (pbrt-v4's RGBGridMedium):
// chromatic media whose colour varies in space. A coefficient without a grid is 1 everywhere.
#include "media/box_medium.h"
#include "media/grid_params.h"
#include "media/medium_params.h"

namespace entropic {
namespace {

class RGBGridMedium final : public BoxMedium {
 public:
  RGBGridMedium(float g, const Transform& to_world, const Point3& p0, const Point3& p1,
                float scale, std::optional<SampledGrid<RGB>> sigma_a,
                std::optional<SampledGrid<RGB>> sigma_s, std::optional<SampledGrid<RGB>> Le,
                float Le_scale)
      : BoxMedium(g, to_world, p0, p1,
                  MajorantGrid(16,
                               [&](const Point3& lo, const Point3& hi) {
                                 auto max_of = [&](const std::optional<SampledGrid<RGB>>& grid) {
                                   return grid ? grid->max_over(lo, hi) : RGB(1);
                                 };
                                 return (max_of(sigma_a) + max_of(sigma_s)) * scale;
                               })),
        scale_(scale),
        sigma_a_(std::move(sigma_a)),
        sigma_s_(std::move(sigma_s)),
        Le_(std::move(Le)),
        Le_scale_(Le_scale) {}

  bool is_emissive() const override { return Le_ && Le_scale_ > 0; }

 protected:
  MediumProperties at_box(const Point3& u) const override {
    auto lookup = [&](const std::optional<SampledGrid<RGB>>& grid) {
      return grid ? grid->lookup(u) : RGB(1);
    };
    return {lookup(sigma_a_) * scale_, lookup(sigma_s_) * scale_,
            is_emissive() ? Le_->lookup(u) * Le_scale_ : RGB(0)};
  }

 private:
  float scale_;
  std::optional<SampledGrid<RGB>> sigma_a_, sigma_s_, Le_;
  float Le_scale_;
};

const Registrar kRegistrar(
    medium_registry(),
    PluginInfo{"", "rgbgrid", "RGB grids of sigma_a, sigma_s and Le over a box",
               concat(grid_size_params(),
                      {{"sigma_a", "rgb", "", "nx*ny*nz absorption coefficients (absent: 1)"},
                       {"sigma_s", "rgb", "", "nx*ny*nz scattering coefficients (absent: 1)"},
                       {"scale", "float", "1", "multiplies sigma_a and sigma_s"},
                       {"g", "float", "0", "Henyey-Greenstein asymmetry in (-1, 1)"},
                       {"Le", "rgb", "", "nx*ny*nz emitted radiances (adds sigma_a Le)"},
                       {"Lescale", "float", "1", "multiplies Le"}})},
    [](const ParamDict& params, const MediumContext& ctx) -> std::shared_ptr<const Medium> {
      GridSize n = read_grid_size(params);
      Point3 p0, p1;
      read_box(params, &p0, &p1);
      float g = read_g(params);
      auto grid = [&](const char* name) { return make_grid(params, name, params.get_rgbs(name), n); };
      return std::make_shared<RGBGridMedium>(g, ctx.medium_to_world, p0, p1,
                                             params.get_float("scale", 1), grid("sigma_a"),
                                             grid("sigma_s"), grid("Le"),
                                             params.get_float("Lescale", 1));
    });

}  // namespace
}  // namespace entropic
