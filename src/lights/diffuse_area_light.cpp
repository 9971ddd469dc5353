// "diffuse" area light: constant radiance leaving one primitive of an emitting shape
// (pbrt-v4's DiffuseAreaLight), nothing where the shape's alpha cuts it out. pbrt-v4's
// "filename" (image-textured emission) is not supported.
#include "core/math.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "lights/emission.h"
#include "lights/light.h"
#include "shapes/shape.h"

namespace entropic {
namespace {

class DiffuseAreaLight final : public Light {
 public:
  DiffuseAreaLight(std::shared_ptr<const Geometry> geometry, int primitive, const RGB& L,
                   bool two_sided, std::shared_ptr<const Texture> alpha)
      : geometry_(std::move(geometry)),
        primitive_(primitive),
        L_(L),
        two_sided_(two_sided),
        alpha_(std::move(alpha)) {}

  LightType type() const override { return LightType::Area; }

  RGB phi() const override {
    return L_ * ((two_sided_ ? 2 : 1) * kPi * geometry_->area(primitive_));
  }

  // A flat emitter's intensity along its normal is L * area; diffuse emission reaches pi/2
  // beyond the normals.
  std::optional<LightBounds> bounds() const override {
    SurfaceBounds sb = geometry_->surface_bounds(primitive_);
    return LightBounds{sb.box, sb.normals, 0, L_.max_component() * geometry_->area(primitive_),
                       two_sided_};
  }

  // Emission leaves the side the surface normal points to (ReverseOrientation is already in
  // the normal), or both sides.
  RGB L(const Point3& p, const Normal3& n, Point2 uv, const Vec3& w) const override {
    if (!two_sided_ && dot(n, w) < 0) return RGB(0);
    if (alpha_ && masked(p, n, uv)) return RGB(0);
    return L_;
  }

  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, Point2 u) const override {
    std::optional<ShapeSample> ss = geometry_->sample_solid_angle(primitive_, ctx.p, u);
    if (!ss || !(ss->pdf > 0)) return std::nullopt;
    Vec3 d = ss->p - ctx.p;
    float d2 = length_squared(d);
    if (d2 == 0) return std::nullopt;
    Vec3 wi = d / std::sqrt(d2);
    RGB Le = L(ss->p, ss->n, ss->uv, -wi);
    if (Le.is_black()) return std::nullopt;
    return LightLiSample{Le, wi, ss->pdf, ss->p, ss->n};
  }

  // A point by area, a cosine-distributed direction on its emitting side (two-sided lights:
  // a side at random, u_dir.x choosing it).
  std::optional<LightLeSample> sample_le(Point2 u_pos, Point2 u_dir) const override {
    ShapeSample ss = geometry_->sample(primitive_, u_pos);
    if (!(ss.pdf > 0)) return std::nullopt;
    Normal3 side = ss.n;
    if (two_sided_) {
      if (u_dir.x < 0.5f) {
        u_dir.x = std::min(u_dir.x * 2, kOneMinusEpsilon);
      } else {
        u_dir.x = std::min((u_dir.x - 0.5f) * 2, kOneMinusEpsilon);
        side = -side;
      }
    }
    Vec3 w_local = sample_cosine_hemisphere(u_dir);
    Vec3 w = Frame::from_z(side).from_local(w_local);
    float pdf_dir = cosine_hemisphere_pdf(w_local.z) * (two_sided_ ? 0.5f : 1.0f);
    RGB Le = L(ss.p, ss.n, ss.uv, w);
    if (Le.is_black() || !(pdf_dir > 0)) return std::nullopt;
    SurfaceInteraction at;
    at.p = ss.p;
    at.n = ss.n;
    return LightLeSample{Le, at.spawn_ray(w), ss.n, ss.pdf, pdf_dir, ss.uv};
  }

  LightLePdf pdf_le(const Point3& p, const Normal3& n, const Vec3& w) const override {
    float cos_theta = dot(n, w);
    if (!two_sided_ && cos_theta <= 0) return {};
    SurfaceInteraction at;
    at.p = p;
    at.n = n;
    return {geometry_->pdf_area(primitive_, at),
            cosine_hemisphere_pdf(std::abs(cos_theta)) * (two_sided_ ? 0.5f : 1.0f)};
  }

  float pdf_li(const LightSampleContext& ctx, const Vec3&,
               const SurfaceInteraction* hit) const override {
    return hit ? geometry_->pdf_solid_angle(primitive_, ctx.p, *hit) : 0;
  }

 private:
  // pbrt-v4's alpha masking of emission: cut out where alpha is 0; where it is a fraction,
  // at that share of the surface's points, chosen by a hash of the point.
  bool masked(const Point3& p, const Normal3& n, Point2 uv) const {
    float a = alpha_->evaluate_float({p, n, uv});
    if (a >= 1) return false;
    return a <= 0 || hash_float(p, n) >= a;
  }

  std::shared_ptr<const Geometry> geometry_;
  int primitive_;
  RGB L_;  // scale included
  bool two_sided_;
  std::shared_ptr<const Texture> alpha_;
};

const Registrar kRegistrar(
    area_light_registry(),
    PluginInfo{"", "diffuse", "Uniform emission from the surface of a shape",
               {{"L", "spectrum", "1 1 1", "emitted radiance"},
                {"scale", "float", "1", "multiplies L"},
                {"twosided", "bool", "false", "emit from both sides of the surface"},
                {"power", "float", "",
                 "if given, scales the light so that the whole shape emits this power "
                 "(pbrt-v4 gives it to each triangle of a mesh)"}}},
    [](const ParamDict& params, const AreaLightContext& ctx) -> std::shared_ptr<Light> {
      RGB L = read_emission(params, "L") * params.get_float("scale", 1);
      bool two_sided = params.get_bool("twosided", false);
      if (params.has("power")) {
        float k_e = (two_sided ? 2 : 1) * kPi * ctx.shape_area;
        L *= target_scale(params, "power", k_e * L.luminance());
      }
      return std::make_shared<DiffuseAreaLight>(ctx.geometry, ctx.primitive, L, two_sided,
                                                ctx.alpha);
    });

}  // namespace
}  // namespace entropic
