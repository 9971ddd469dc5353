// Several triangle lights of very different sizes and powers over a diffuse floor, with a
// known answer: the floor's radiance is albedo / pi times the irradiance, the sum over the
// lights of L times Lambert's projected solid angle. The path tracer finds each light both by
// light sampling and by BSDF sampling, and weighs the two by MIS with the probability of
// choosing that light; a weight that forgets it leaves the large, dim light too dark.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>
#include <vector>

#include "lights/lambert_test_util.h"
#include "render_helpers.h"

namespace entropic::test {
namespace {

struct TriangleLight {
  std::vector<Point3> corners;  // wound so that the emitting side faces the origin
  float L;
};

// Areas 18, 0.0025 and 0.72, powers (L pi area) 17, 0.71 and 13.6: the power sampler chooses
// them with probabilities 0.54, 0.023 and 0.43, the uniform one with 1/3 each, the BVH one by
// their estimated irradiance at each floor point. Seen from the
// origin they do not overlap, so none shadows another.
const std::vector<TriangleLight> kLights = {
    {{{-3, -3, 2}, {0, 3, 2}, {3, -3, 2}}, 0.3f},             // large and dim, overhead
    {{{1, 0.5f, 1}, {1.05f, 0.55f, 1}, {1.1f, 0.5f, 1}}, 90},  // small and bright
    {{{-2.5f, 0.5f, 0.4f}, {-2.2f, 1.5f, 1.2f}, {-2.6f, -0.5f, 1}}, 6},  // tilted, low
};
constexpr float kAlbedo = 0.5f;

// An orthographic camera 0.5 above the floor looks straight down at a 0.02-wide patch around
// the origin (the irradiance varies across it by under 0.1%); one bounce: direct light only.
std::string scene(const std::string& light_sampler) {
  std::string text = fmt::format(R"(
LookAt 0 0 0.5  0 0 0  0 1 0
Camera "orthographic" "float screenwindow" [ -0.01 0.01 -0.01 0.01 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
PixelFilter "box"
Sampler "sobol" "integer pixelsamples" [ 512 ]
Integrator "path" "integer maxdepth" [ 1 ] "string lightsampler" "{}"
WorldBegin
Material "diffuse" "rgb reflectance" [ {} {} {} ]
Shape "trianglemesh" "point3 P" [ -10 -10 0  10 -10 0  10 10 0  -10 10 0 ]
    "integer indices" [ 0 1 2  0 2 3 ]
)",
                                 light_sampler, kAlbedo, kAlbedo, kAlbedo);
  for (const TriangleLight& light : kLights) {
    text += fmt::format("AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [ {} {} {} ]\n",
                        light.L, light.L, light.L);
    text += "Shape \"trianglemesh\" \"point3 P\" [";
    for (const Point3& p : light.corners) text += fmt::format(" {} {} {}", p.x, p.y, p.z);
    text += " ] \"integer indices\" [ 0 1 2 ]\nAttributeEnd\n";
  }
  return text;
}

// The pixels' scatter puts the image mean's standard error at 0.03% (0.4% at a quarter of the
// pixels and half the samples, where the small light's fireflies show), so 1% is far outside
// the noise.
TEST(MultilightIrradiance, FloorRadianceIsAlbedoOverPiTimesLambertsIrradiance) {
  double irradiance = 0;
  for (const TriangleLight& light : kLights)
    irradiance += light.L * projected_solid_angle({0, 0, 0}, {0, 0, 1}, light.corners);
  double expected = kAlbedo / kPi * irradiance;
  for (const char* light_sampler : {"uniform", "power", "bvh"}) {
    RGB m = mean_rgb(render_scene_text(scene(light_sampler)));
    EXPECT_NEAR(m.g, expected, 0.01 * expected) << light_sampler;
  }
}

}  // namespace
}  // namespace entropic::test
