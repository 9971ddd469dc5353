// "point": an isotropic point light (pbrt-v4's PointLight).
#include "core/math.h"
#include "core/sampling.h"
#include "lights/emission.h"
#include "lights/position_light.h"

namespace entropic {
namespace {

class PointLight final : public PositionLight {
 public:
  PointLight(const Point3& p, const RGB& I) : PositionLight(p), I_(I) {}

  RGB phi() const override { return 4 * kPi * I_; }
  std::optional<LightBounds> bounds() const override { return point_bounds(I_.max_component()); }

  std::optional<LightLeSample> sample_le(Point2, Point2 u_dir) const override {
    return LightLeSample{I_, Ray{p_, sample_uniform_sphere(u_dir)}, {}, 1, uniform_sphere_pdf()};
  }

  LightLePdf pdf_le(const Point3&, const Normal3&, const Vec3&) const override {
    return {0, uniform_sphere_pdf()};
  }

 private:
  RGB intensity(const Vec3&) const override { return I_; }

  RGB I_;  // radiant intensity, scale included
};

const Registrar kRegistrar(
    light_registry(),
    PluginInfo{"", "point", "Isotropic point light",
               {{"I", "spectrum", "1 1 1", "radiant intensity (default: the illuminant's white)"},
                {"scale", "float", "1", "multiplies I"},
                {"power", "float", "", "if given, scales the light to emit this power"},
                {"from", "point3", "0 0 0", "position in light space"}}},
    [](const ParamDict& params, const LightContext& ctx) -> std::shared_ptr<Light> {
      RGB I = read_emission(params, "I") * params.get_float("scale", 1);
      I *= target_scale(params, "power", 4 * kPi * I.luminance());
      Point3 from = params.get_point3("from", Point3(0, 0, 0));
      return std::make_shared<PointLight>(ctx.light_to_world.point(from), I);
    });

}  // namespace
}  // namespace entropic
