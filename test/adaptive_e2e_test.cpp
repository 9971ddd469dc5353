// The adaptive sampler end to end: scene text through the parser, the builder and the path
// integrator. The main scene is an emitting sphere (radius 0.6) seen by an orthographic camera
// against black: every pixel wholly on or off the sphere is constant, so only the pixels its
// outline crosses have contrast.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/math.h"
#include "render_helpers.h"

namespace entropic::test {
namespace {

constexpr int kRes = 16;
constexpr float kRadius = 0.6f;

std::string sphere_scene(const std::string& sampler) {
  return "LookAt 0 0 5  0 0 0  0 1 0\n"
         "Camera \"orthographic\"\n"
         "Film \"rgb\" \"integer xresolution\" [16] \"integer yresolution\" [16]\n"
         "PixelFilter \"box\"\n"
         "Integrator \"path\" \"integer maxdepth\" [2]\n" +
         sampler +
         "\nWorldBegin\n"
         "AttributeBegin\n"
         "  Material \"diffuse\" \"rgb reflectance\" [0 0 0]\n"
         "  AreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\n"
         "  Shape \"sphere\" \"float radius\" [0.6]\n"
         "AttributeEnd\n";
}

// Whether the sphere's outline crosses pixel (x, y); the screen window is [-1, 1]^2, so a pixel
// is 2/16 wide (the picture is symmetric, so the direction of the y axis does not matter).
bool on_outline(int x, int y) {
  const float size = 2.0f / kRes;
  const float x0 = -1 + x * size, y0 = -1 + y * size, x1 = x0 + size, y1 = y0 + size;
  auto nearest = [](float lo, float hi) { return lo > 0 ? lo : hi < 0 ? hi : 0.0f; };
  const float near_x = nearest(x0, x1), near_y = nearest(y0, y1);
  const float far_x = std::max(std::abs(x0), std::abs(x1));
  const float far_y = std::max(std::abs(y0), std::abs(y1));
  return std::hypot(near_x, near_y) < kRadius && std::hypot(far_x, far_y) > kRadius;
}

struct Rendered {
  RenderStats stats;
  BuiltScene built;
  long long samples(int x, int y) const { return built.scene.film->pixel_samples({x, y}); }
};

Rendered render(const std::string& text) {
  Rendered r{{}, build_scene(read_scene_string(text, "adaptive.pbrt"))};
  RenderOptions options;
  options.quiet = true;
  r.stats = r.built.integrator->render(r.built.scene, options);
  return r;
}

// Mean spp of the outline pixels and of the others.
std::pair<double, double> outline_and_flat_spp(const Rendered& r) {
  double outline = 0, flat = 0;
  int n_outline = 0, n_flat = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      if (on_outline(x, y)) outline += double(r.samples(x, y)), ++n_outline;
      else flat += double(r.samples(x, y)), ++n_flat;
    }
  EXPECT_GT(n_outline, 20);
  EXPECT_GT(n_flat, 100);
  return {outline / n_outline, flat / n_flat};
}

TEST(AdaptiveEndToEnd, EveryCriterionMeetsTheTargetAndRefinesTheOutline) {
  for (const char* criterion : {"cc", "ic", "ct", "pv", "ec", "kl", "cs", "hl", "kl-sqrt",
                                "cs-sqrt", "hl-sqrt", "cycles"}) {
    Rendered r = render(sphere_scene(std::string("Sampler \"adaptive\" \"string criterion\" \"") +
                                     criterion + "\" \"float targetspp\" [16]"));
    EXPECT_NEAR(r.stats.avg_spp, 16, 16 * 0.02) << criterion;
    auto [outline, flat] = outline_and_flat_spp(r);
    EXPECT_GT(outline, 2 * flat) << criterion;
  }
}

TEST(AdaptiveEndToEnd, TreeWithEcAndAThresholdGivesWholeLeaves) {
  Rendered r = render(sphere_scene(
      "Sampler \"adaptive\" \"string scheme\" \"tree\" \"string criterion\" \"ec\" "
      "\"integer nodesamples\" [4] \"float threshold\" [0.01]"));
  long long most = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      long long n = r.samples(x, y);
      EXPECT_EQ(n % 4, 0) << x << " " << y;
      EXPECT_EQ((n / 4 - 1) % 3, 0) << x << " " << y;  // each split: one leaf becomes four
      if (!on_outline(x, y)) {
        EXPECT_EQ(n, 4) << x << " " << y;
      }
      most = std::max(most, n);
    }
  EXPECT_GT(most, 4);
  auto [outline, flat] = outline_and_flat_spp(r);
  EXPECT_GT(outline, flat);
}

Rendered render_with_threads(const std::string& text, int threads) {
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, size_t(threads));
  return render(text);
}

TEST(AdaptiveEndToEnd, TreeTargetSppThroughThePathIntegratorIsDeterministic) {
  const std::string text = sphere_scene(
      "Sampler \"adaptive\" \"string scheme\" \"tree\" \"string criterion\" \"ec\" "
      "\"float targetspp\" [24]");
  Rendered one = render_with_threads(text, 1), two = render_with_threads(text, 2);
  EXPECT_NEAR(one.stats.avg_spp, 24, 24 * 0.02);
  auto [outline, flat] = outline_and_flat_spp(one);
  EXPECT_GT(outline, 2 * flat);
  Image a = one.built.scene.film->image(), b = two.built.scene.film->image();
  EXPECT_TRUE(a.data() == b.data());
  EXPECT_EQ(one.stats.camera_samples, two.stats.camera_samples);
}

// The sphere lights a diffuse floor, so that the path integrator uses many sampler dimensions.
std::string lit_floor_scene(const std::string& sampler) {
  return "LookAt 0 -4 2  0 0 0  0 0 1\n"
         "Camera \"perspective\" \"float fov\" [40]\n"
         "Film \"rgb\" \"integer xresolution\" [12] \"integer yresolution\" [12]\n"
         "Integrator \"path\" \"integer maxdepth\" [3]\n" +
         sampler +
         "\nWorldBegin\n"
         "AttributeBegin\n"
         "  Translate 0 0 0.5\n"
         "  AreaLightSource \"diffuse\" \"rgb L\" [4 4 4]\n"
         "  Shape \"sphere\" \"float radius\" [0.3]\n"
         "AttributeEnd\n"
         "Shape \"trianglemesh\" \"point3 P\" [-2 -2 0  2 -2 0  2 2 0  -2 2 0]\n"
         "  \"integer indices\" [0 1 2 0 2 3]\n";
}

TEST(AdaptiveEndToEnd, InfiniteThresholdEqualsTheBaseSamplerBitwise) {
  Image uniform =
      render_scene_text(lit_floor_scene("Sampler \"sobol\" \"integer pixelsamples\" [8]"));
  SceneDescription d = read_scene_string(
      lit_floor_scene("Sampler \"adaptive\" \"integer initialsamples\" [8]"), "adaptive.pbrt");
  d.sampler.params.set_float("threshold", kInfinity);
  BuiltScene built = build_scene(d);
  RenderOptions options;
  options.quiet = true;
  RenderStats stats = built.integrator->render(built.scene, options);
  EXPECT_EQ(stats.min_spp, 8u);
  EXPECT_EQ(stats.max_spp, 8u);
  Image adaptive = built.scene.film->image();
  ASSERT_EQ(uniform.width(), adaptive.width());
  double sum = 0;
  for (int y = 0; y < uniform.height(); ++y)
    for (int x = 0; x < uniform.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(uniform.at(x, y, c), adaptive.at(x, y, c)) << x << " " << y << " " << c;
        sum += uniform.at(x, y, c);
      }
  EXPECT_GT(sum, 0);  // the floor is lit
}

}  // namespace
}  // namespace entropic::test
