// "goniometric": a point light whose intensity over directions is an image (pbrt-v4's
// GoniometricLight), in the equal-area octahedral parameterisation of the sphere. As in
// pbrt-v4 the image is monochrome (the average of R, G and B) and tints the spectrum "I";
// the image's centre is light-space +y, so that a photometric web's vertical axis is "up".
#include <algorithm>

#include "core/math.h"
#include "core/sampling.h"
#include "core/sphere_mapping.h"
#include "lights/emission.h"
#include "lights/position_light.h"

namespace entropic {
namespace {

// Exchanges y and z: the equal-area map's pole +z becomes light-space +y (its own inverse).
Transform swap_yz() {
  Matrix4 m;
  m.m = {{{1, 0, 0, 0}, {0, 0, 1, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}}};
  return Transform(m, m);
}

class GoniometricLight final : public PositionLight {
 public:
  // `values` holds the res x res image, row 0 first; map_to_world includes swap_yz().
  GoniometricLight(const Transform& map_to_world, const RGB& I, std::vector<float> values,
                   int res)
      : PositionLight(map_to_world.point(Point3(0, 0, 0))),
        map_to_world_(map_to_world),
        world_to_map_(map_to_world.inverse()),
        I_(I),
        values_(std::move(values)),
        res_(res),
        distribution_(values_, res, res) {}

  // Every pixel of the equal-area map covers 4 pi / res^2 sr.
  RGB phi() const override {
    double sum = 0;
    for (float v : values_) sum += v;
    return I_ * float(4 * kPi * sum / values_.size());
  }

  // Every direction, at the image's brightest.
  std::optional<LightBounds> bounds() const override {
    return point_bounds(I_.max_component() * *std::max_element(values_.begin(), values_.end()));
  }

  // Directions in proportion to the image: a pixel's density is uniform over its solid angle.
  std::optional<LightLeSample> sample_le(Point2, Point2 u_dir) const override {
    float pdf_uv;
    Point2 uv = distribution_.sample(u_dir, &pdf_uv);
    RGB I = I_ * value(uv);
    if (!(pdf_uv > 0) || I.is_black()) return std::nullopt;
    Vec3 w = normalize(map_to_world_.vector(equal_area_square_to_sphere(uv)));
    return LightLeSample{I, Ray{p_, w}, {}, 1, pdf_uv * kInv4Pi};
  }

  LightLePdf pdf_le(const Point3&, const Normal3&, const Vec3& w) const override {
    return {0, distribution_.pdf(map_uv(w)) * kInv4Pi};
  }

 private:
  Point2 map_uv(const Vec3& w_world) const {
    return equal_area_sphere_to_square(normalize(world_to_map_.vector(w_world)));
  }
  // The nearest pixel, as pbrt-v4 looks it up.
  float value(Point2 uv) const {
    int x = std::clamp(int(uv.x * res_), 0, res_ - 1);
    int y = std::clamp(int(uv.y * res_), 0, res_ - 1);
    return values_[size_t(y) * res_ + x];
  }
  RGB intensity(const Vec3& w) const override { return I_ * value(map_uv(w)); }

  Transform map_to_world_, world_to_map_;
  RGB I_;  // scale and power included
  std::vector<float> values_;
  int res_;
  PiecewiseConstant2D distribution_;
};

const Registrar kRegistrar(
    light_registry(),
    PluginInfo{"", "goniometric",
               "Point light with an intensity distribution over directions from an image",
               {{"filename", "string", "",
                 "square equal-area octahedral image (pbrt-v4's format); its average of "
                 "R, G, B multiplies I; the image centre is light-space +y"},
                {"I", "spectrum", "1 1 1", "radiant intensity (default: the illuminant's white)"},
                {"scale", "float", "1", "multiplies I"},
                {"power", "float", "", "if given, scales the light to emit this power"}}},
    [](const ParamDict& params, const LightContext& ctx) -> std::shared_ptr<Light> {
      if (params.get_string("filename", "").empty())
        throw_error(params.loc(),
                    "goniometric light: 'filename' (an equal-area image) is required");
      Image image = read_light_image(params, ctx.search_directory);
      if (image.width() != image.height())
        throw_error(params.find("filename")->loc,
                    "goniometric light: image '{}' is {}x{}; expected a square equal-area "
                    "octahedral image (pbrt-v4's format)",
                    params.get_string("filename", ""), image.width(), image.height());
      int res = image.width();
      std::vector<float> values(size_t(res) * res);
      double sum = 0;
      for (int y = 0; y < res; ++y)
        for (int x = 0; x < res; ++x)
          sum += values[size_t(y) * res + x] = std::max(0.0f, image.rgb_at(x, y).average());
      RGB I = read_emission(params, "I") * params.get_float("scale", 1);
      I *= target_scale(params, "power", float(4 * kPi * sum / values.size()) * I.luminance());
      return std::make_shared<GoniometricLight>(ctx.light_to_world * swap_yz(), I,
                                                std::move(values), res);
    });

}  // namespace
}  // namespace entropic
