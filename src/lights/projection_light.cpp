// "projection": a point light that projects an image like a slide projector (pbrt-v4's
// ProjectionLight). It looks down light-space +z with +y up: the image's top row lights +y,
// its left column -x. "fov" spans the image's shorter side; directions outside the frustum
// receive nothing.
#include "core/math.h"
#include "core/sampling.h"
#include "lights/emission.h"
#include "lights/position_light.h"

namespace entropic {
namespace {

// Directions this close to the image plane's horizon emit nothing (pbrt-v4's near plane).
constexpr float kHither = 1e-3f;

// Solid angle that the rectangle [x0, x1] x [y0, y1] of the plane z = 1 subtends at the
// origin, by inclusion-exclusion of the corner-anchored rectangles, atan(xy / sqrt(1+x²+y²)).
double rectangle_solid_angle(double x0, double x1, double y0, double y1) {
  auto F = [](double x, double y) { return std::atan(x * y / std::sqrt(1 + x * x + y * y)); };
  return F(x1, y1) - F(x0, y1) - F(x1, y0) + F(x0, y0);
}

class ProjectionLight final : public PositionLight {
 public:
  ProjectionLight(const Transform& light_to_world, const Image& image, float scale, float fov)
      : PositionLight(light_to_world.point(Point3(0, 0, 0))),
        light_to_world_(light_to_world),
        world_to_light_(light_to_world.inverse()),
        width_(image.width()),
        height_(image.height()),
        pixels_(size_t(width_) * height_),
        pixel_solid_angles_(pixels_.size()) {
    // Half-extents of the image on the plane z = 1.
    float aspect = float(width_) / height_, t = std::tan(radians(fov) / 2);
    half_x_ = aspect > 1 ? t * aspect : t;
    half_y_ = aspect > 1 ? t : t / aspect;
    std::vector<float> weights(pixels_.size());
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        size_t i = size_t(y) * width_ + x;
        pixels_[i] = clamp_zero(image.rgb_at(x, y)) * scale;
        Point2 s0 = plane_point({float(x) / width_, float(y + 1) / height_});
        Point2 s1 = plane_point({float(x + 1) / width_, float(y) / height_});
        pixel_solid_angles_[i] = float(rectangle_solid_angle(s0.x, s1.x, s0.y, s1.y));
        weights[i] = pixels_[i].luminance() * pixel_solid_angles_[i];
      }
    }
    distribution_ = PiecewiseConstant2D(weights, width_, height_);
  }

  // Multiplies every pixel by `factor` (for `power`). The sampling distribution stays as it
  // is: its weights only scale, so the light is not built again.
  void rescale(float factor) {
    for (RGB& p : pixels_) p *= factor;
  }

  // Each pixel's intensity over its exact solid angle (pbrt-v4 approximates it by cos^3 at
  // the pixel centre).
  RGB phi() const override {
    RGB sum(0);
    for (size_t i = 0; i < pixels_.size(); ++i) sum += pixels_[i] * pixel_solid_angles_[i];
    return sum;
  }

  // The frustum's cone: from +z to the image's corners.
  std::optional<LightBounds> bounds() const override {
    float peak = 0;
    for (const RGB& p : pixels_) peak = std::max(peak, p.max_component());
    float cos_corner = 1 / std::sqrt(1 + sqr(half_x_) + sqr(half_y_));
    return point_bounds(peak, world_cone(light_to_world_, {0, 0, 1}, cos_corner));
  }

  // A point of the image in proportion to its power; the area density on the plane z = 1
  // becomes a solid-angle density through dA = dw / cos^3(theta).
  std::optional<LightLeSample> sample_le(Point2, Point2 u_dir) const override {
    float pdf_uv;
    Point2 uv = distribution_.sample(u_dir, &pdf_uv);
    const RGB& I = pixel(uv);
    if (!(pdf_uv > 0) || I.is_black()) return std::nullopt;
    Point2 s = plane_point(uv);
    Vec3 w_light = normalize(Vec3(s.x, s.y, 1));
    Vec3 w = normalize(light_to_world_.vector(w_light));
    return LightLeSample{I, Ray{p_, w}, {}, 1, dir_pdf(pdf_uv, w_light.z)};
  }

  LightLePdf pdf_le(const Point3&, const Normal3&, const Vec3& w) const override {
    Vec3 w_light = normalize(world_to_light_.vector(w));
    auto uv = image_uv(w_light);
    return {0, uv ? dir_pdf(distribution_.pdf(*uv), w_light.z) : 0};
  }

 private:
  RGB intensity(const Vec3& w) const override {
    auto uv = image_uv(normalize(world_to_light_.vector(w)));
    return uv ? pixel(*uv) : RGB(0);
  }
  // Image coordinates (u right, v down, in [0, 1]) and the point of the plane z = 1.
  Point2 plane_point(Point2 uv) const {
    return {(2 * uv.x - 1) * half_x_, (1 - 2 * uv.y) * half_y_};
  }
  std::optional<Point2> image_uv(const Vec3& w_light) const {
    if (w_light.z < kHither) return std::nullopt;
    float u = (w_light.x / w_light.z / half_x_ + 1) / 2;
    float v = (1 - w_light.y / w_light.z / half_y_) / 2;
    if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) return std::nullopt;
    return Point2(u, v);
  }
  float dir_pdf(float pdf_uv, float cos_theta) const {
    return pdf_uv / (4 * half_x_ * half_y_ * cos_theta * cos_theta * cos_theta);
  }
  // The nearest pixel, as pbrt-v4 looks it up.
  const RGB& pixel(Point2 uv) const {
    int x = std::clamp(int(uv.x * width_), 0, width_ - 1);
    int y = std::clamp(int(uv.y * height_), 0, height_ - 1);
    return pixels_[size_t(y) * width_ + x];
  }

  Transform light_to_world_, world_to_light_;
  int width_, height_;
  float half_x_ = 0, half_y_ = 0;
  std::vector<RGB> pixels_;  // scale and power included
  std::vector<float> pixel_solid_angles_;
  PiecewiseConstant2D distribution_;
};

const Registrar kRegistrar(
    light_registry(),
    PluginInfo{"", "projection", "Point light projecting an image, like a slide projector",
               {{"filename", "string", "", "the projected RGB image (required)"},
                {"fov", "float", "90", "field of view across the image's shorter side, degrees"},
                {"scale", "float", "1", "multiplies the image"},
                {"power", "float", "", "if given, scales the light to emit this power"}}},
    [](const ParamDict& params, const LightContext& ctx) -> std::shared_ptr<Light> {
      if (params.get_string("filename", "").empty())
        throw_error(params.loc(),
                    "projection light: 'filename' (the projected image) is required");
      float fov = params.get_float("fov", 90);
      if (!(fov > 0 && fov < 180))
        throw_error(params.find("fov")->loc, "'fov' must be in (0, 180) degrees");
      Image image = read_light_image(params, ctx.search_directory);
      auto light = std::make_shared<ProjectionLight>(ctx.light_to_world, image,
                                                     params.get_float("scale", 1), fov);
      light->rescale(target_scale(params, "power", light->phi().luminance()));
      return light;
    });

}  // namespace
}  // namespace entropic
