// volpath against hand-computed radiance: Beer-Lambert absorption along a chord, emission of an
// absorbing medium, the camera's medium, a white furnace of a purely scattering chromatic
// medium, agreement with path where there are no media, and determinism across threads.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <string>

#include "render_helpers.h"

namespace entropic::test {
namespace {

// An orthographic view down the axis of a sphere of radius 10 filled with `medium` (a
// MakeNamedMedium's parameters), inside an environment of radiance `env`: every camera ray
// crosses a chord of length 20 (within 5e-7 over the tiny screen window).
std::string chord_scene(const std::string& medium, float env, int spp = 64,
                        const std::string& integrator = "volpath") {
  return R"(
LookAt 0 0 30  0 0 0  0 1 0
Camera "orthographic" "float screenwindow" [ -0.01 0.01 -0.01 0.01 ]
Sampler "zsobol" "integer pixelsamples" [ )" + std::to_string(spp) + R"( ]
Integrator ")" + integrator + R"(" "integer maxdepth" [ 100 ]
PixelFilter "box"
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
LightSource "infinite" "rgb L" [ )" + std::to_string(env) + " " + std::to_string(env) + " " +
         std::to_string(env) + R"( ]
MakeNamedMedium "m" "string type" "homogeneous" )" + medium + R"(
AttributeBegin
MediumInterface "m" ""
Material "interface"
Shape "sphere" "float radius" [ 10 ]
AttributeEnd
)";
}

// Absorption only: the environment arrives attenuated by exp(-sigma_a 20) per channel, here
// exp(-0.2), exp(-1) and exp(-2), with a different absorption in each channel (spectral MIS).
TEST(VolPath, AbsorptionAlongAChordIsBeerLambert) {
  Image image = render_scene_text(
      chord_scene(R"("rgb sigma_a" [ 0.01 0.05 0.1 ] "rgb sigma_s" [ 0 0 0 ])", 1));
  expect_near_rgb(image, RGB(0.8187308f, 0.3678794f, 0.1353353f), "absorbing chord");
}

// An emitting, absorbing medium before a black background: L = Le (1 - exp(-sigma_a 20)).
TEST(VolPath, EmissionOfAnAbsorbingMedium) {
  Image image = render_scene_text(chord_scene(
      R"("rgb sigma_a" [ 0.05 0.05 0.05 ] "rgb sigma_s" [ 0 0 0 ] "rgb Le" [ 1 2 0.5 ])", 0));
  float k = 1 - std::exp(-1.0f);
  expect_near_rgb(image, RGB(k, 2 * k, 0.5f * k), "emitting chord");
}

// The camera sits in the medium current at Camera (the outside of MediumInterface), at the
// centre of the sphere whose inside is that medium: every ray crosses 10 units of it.
TEST(VolPath, CameraMediumAttenuatesFromTheEye) {
  Image image = render_scene_text(R"(
MakeNamedMedium "fog" "string type" "homogeneous" "rgb sigma_a" [ 0.02 0.1 0.2 ] "rgb sigma_s" [ 0 0 0 ]
MediumInterface "" "fog"
LookAt 0 0 0  0 0 -1  0 1 0
Camera "perspective" "float fov" [ 60 ]
Sampler "zsobol" "integer pixelsamples" [ 16 ]
Integrator "volpath"
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
LightSource "infinite" "rgb L" [ 1 1 1 ]
MediumInterface "fog" ""
Material "interface"
Shape "sphere" "float radius" [ 10 ]
)");
  expect_near_rgb(image, RGB(std::exp(-0.2f), std::exp(-1.0f), std::exp(-2.0f)), "camera medium");
}

// The white furnace: a sphere without a BSDF holding a medium of albedo 1 (chromatic: optical
// radius 0.5, 1 and 2) in an environment of radiance 1. Scattering conserves the light, so
// every pixel, through the medium or not, sees radiance 1.
std::string furnace_scene(const std::string& integrator) {
  return R"(
LookAt 0 0 4  0 0 0  0 1 0
Camera "perspective" "float fov" [ 30 ]
Sampler "zsobol" "integer pixelsamples" [ 64 ]
Integrator ")" + integrator + R"(" "integer maxdepth" [ 10000 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
LightSource "infinite" "rgb L" [ 1 1 1 ]
MakeNamedMedium "fog" "string type" "homogeneous" "rgb sigma_a" [ 0 0 0 ] "rgb sigma_s" [ 0.5 1 2 ] "float g" [ 0.5 ]
MediumInterface "fog" ""
Material "interface"
Shape "sphere" "float radius" [ 1 ]
)";
}

TEST(VolPath, WhiteFurnaceOfAPurelyScatteringMedium) {
  expect_near_rgb(render_scene_text(furnace_scene("volpath")), RGB(1), "white furnace");
}

// simplevolpath (delta tracking only, one channel a path, three times its estimate) on the
// same chords and furnace: the same hand-computed values, with more noise.
TEST(SimpleVolPath, AbsorptionEmissionAndTheFurnace) {
  expect_near_rgb(render_scene_text(chord_scene(
                      R"("rgb sigma_a" [ 0.01 0.05 0.1 ] "rgb sigma_s" [ 0 0 0 ])", 1, 256,
                      "simplevolpath")),
                  RGB(0.8187308f, 0.3678794f, 0.1353353f), "simplevolpath: absorbing chord");
  float k = 1 - std::exp(-1.0f);
  expect_near_rgb(render_scene_text(chord_scene(
                      R"("rgb sigma_a" [ 0.05 0.05 0.05 ] "rgb sigma_s" [ 0 0 0 ] "rgb Le" [ 1 2 0.5 ])",
                      0, 256, "simplevolpath")),
                  RGB(k, 2 * k, 0.5f * k), "simplevolpath: emitting chord");
  expect_near_rgb(render_scene_text(furnace_scene("simplevolpath")), RGB(1),
                  "simplevolpath: white furnace");
}

// Without media volpath and path estimate the same radiance (they weigh light and BSDF
// samples with different MIS heuristics, so only within noise): the Cornell box.
TEST(VolPath, AgreesWithPathWithoutMedia) {
  std::string cornell = std::string(ENTROPIC_SOURCE_DIR) + "/scenes/cornell-box/scene.pbrt";
  SceneDescription d = read_file_at(cornell, 24, 24, 64);
  RGB path = mean_rgb(render_description(d));
  d.integrator.name = "volpath";
  MeanAndError vol = mean_and_error(render_description(d));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(vol.mean[c], path[c], 0.02f * path[c]) << c;
}

Image render_threads(const std::string& text, int threads) {
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, size_t(threads));
  return render_scene_text(text);
}

// A grid medium lit by a point light, with scattering: bitwise the same for 1 and 2 threads.
TEST(VolPath, OneAndTwoThreadsGiveBitwiseIdenticalImages) {
  std::string text = std::string("Sampler \"zsobol\" \"integer pixelsamples\" [ 4 ]\n") + R"(
LookAt 0 0 3  0 0 0  0 1 0
Camera "perspective" "float fov" [ 40 ]
Integrator "volpath"
Film "rgb" "integer xresolution" [ 32 ] "integer yresolution" [ 32 ]
WorldBegin
LightSource "point" "point3 from" [ 1 1 1 ] "rgb I" [ 3 3 3 ]
MakeNamedMedium "smoke" "string type" "uniformgrid" "integer nx" [ 2 ] "integer ny" [ 2 ] "integer nz" [ 2 ]
  "float density" [ 0 1 2 3 4 5 6 7 ] "point3 p0" [ -1 -1 -1 ] "point3 p1" [ 1 1 1 ]
  "rgb sigma_a" [ 0.2 0.3 0.4 ] "rgb sigma_s" [ 1 0.8 0.6 ]
AttributeBegin
MediumInterface "smoke" ""
Material "interface"
Shape "sphere" "float radius" [ 1 ]
AttributeEnd
Material "diffuse"
Translate 0 -1.2 0
Shape "trianglemesh" "point3 P" [ -3 0 -3  3 0 -3  -3 0 3  3 0 3 ] "integer indices" [ 0 1 2  2 1 3 ]
)";
  Image a = render_threads(text, 1), b = render_threads(text, 2);
  EXPECT_TRUE(images_identical(a, b));
  EXPECT_GT(mean_rgb(a).g, 0.01f);
}

}  // namespace
}  // namespace entropic::test
