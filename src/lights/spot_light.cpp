// "spot": a point light emitting in a cone with a smooth falloff (pbrt-v4's SpotLight).
#include "core/math.h"
#include "core/sampling.h"
#include "lights/emission.h"
#include "lights/position_light.h"

namespace entropic {
namespace {

// Hermite interpolation from 0 at x <= a to 1 at x >= b.
float smooth_step(float x, float a, float b) {
  if (a == b) return x < a ? 0.0f : 1.0f;
  float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

class SpotLight final : public PositionLight {
 public:
  // `axis` is the unit cone axis in light space; the cone's intensity falls from full at
  // cos_start to zero at cos_end.
  SpotLight(const Transform& light_to_world, const Point3& from, const Vec3& axis, const RGB& I,
            float cos_start, float cos_end)
      : PositionLight(light_to_world.point(from)),
        light_to_world_(light_to_world),
        world_to_light_(light_to_world.inverse()),
        axis_(axis),
        I_(I),
        cos_start_(cos_start),
        cos_end_(cos_end) {}

  // The falloff integrates in closed form: the smoothstep averages 1/2 over [cos_end, cos_start].
  RGB phi() const override {
    return I_ * (2 * kPi * ((1 - cos_start_) + (cos_start_ - cos_end_) / 2));
  }

  // Full intensity within the falloff's start, none beyond its end.
  std::optional<LightBounds> bounds() const override {
    float cos_theta_e = std::cos(safe_acos(cos_end_) - safe_acos(cos_start_));
    return point_bounds(I_.max_component(), world_cone(light_to_world_, axis_, cos_start_),
                        cos_theta_e);
  }

  // Directions uniform in the cone (in light space; a CTM that is not a rotation makes the
  // density approximate, as in pbrt-v4).
  std::optional<LightLeSample> sample_le(Point2, Point2 u_dir) const override {
    Vec3 w_light = Frame::from_z(axis_).from_local(sample_uniform_cone(u_dir, cos_end_));
    Vec3 w = normalize(light_to_world_.vector(w_light));
    float falloff = falloff_towards(w);
    if (falloff == 0) return std::nullopt;
    return LightLeSample{I_ * falloff, Ray{p_, w}, {}, 1, uniform_cone_pdf(cos_end_)};
  }

  LightLePdf pdf_le(const Point3&, const Normal3&, const Vec3& w) const override {
    return {0, falloff_towards(w) > 0 ? uniform_cone_pdf(cos_end_) : 0};
  }

 private:
  RGB intensity(const Vec3& w) const override { return I_ * falloff_towards(w); }
  // The falloff of emission along world direction `w`. The angle is measured in light space,
  // as in pbrt-v4, so that a scaled CTM keeps the cone.
  float falloff_towards(const Vec3& w) const {
    float cos_theta = dot(normalize(world_to_light_.vector(w)), axis_);
    return smooth_step(cos_theta, cos_end_, cos_start_);
  }

  Transform light_to_world_, world_to_light_;
  Vec3 axis_;
  RGB I_;
  float cos_start_, cos_end_;
};

const Registrar kRegistrar(
    light_registry(),
    PluginInfo{"", "spot", "Point light emitting in a cone, with a smooth falloff at its edge",
               {{"I", "spectrum", "1 1 1", "radiant intensity on the axis"},
                {"scale", "float", "1", "multiplies I"},
                {"power", "float", "", "if given, scales the light to emit this power"},
                {"from", "point3", "0 0 0", "position in light space"},
                {"to", "point3", "0 0 1", "a point on the cone axis"},
                {"coneangle", "float", "30", "half-angle of the cone, in degrees"},
                {"conedelta", "float", "5", "width of the falloff inside the cone, in degrees"}}},
    [](const ParamDict& params, const LightContext& ctx) -> std::shared_ptr<Light> {
      Point3 from = params.get_point3("from", Point3(0, 0, 0));
      Point3 to = params.get_point3("to", Point3(0, 0, 1));
      if (from == to) throw_error(params.loc(), "spot light: 'from' and 'to' coincide");
      float cone = params.get_float("coneangle", 30);
      float delta = params.get_float("conedelta", 5);
      if (!(cone > 0 && cone <= 180))
        throw_error(params.find("coneangle")->loc, "'coneangle' must be in (0, 180] degrees");
      if (!(delta >= 0 && delta <= cone))
        throw_error(params.find("conedelta")->loc, "'conedelta' must be in [0, coneangle]");
      float cos_end = std::cos(radians(cone));
      float cos_start = std::cos(radians(cone - delta));
      RGB I = read_emission(params, "I") * params.get_float("scale", 1);
      float k_e = 2 * kPi * ((1 - cos_start) + (cos_start - cos_end) / 2);
      I *= target_scale(params, "power", k_e * I.luminance());
      return std::make_shared<SpotLight>(ctx.light_to_world, from, normalize(to - from), I,
                                         cos_start, cos_end);
    });

}  // namespace
}  // namespace entropic
