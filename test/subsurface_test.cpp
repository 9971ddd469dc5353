// The "subsurface" material as entropic renders it, a dielectric boundary around a homogeneous
// interior medium: bitwise the image of that scene written out (a dielectric sphere with its
// medium through MediumInterface) under volpath and bdpt, which agree within noise; a white
// furnace of a non-absorbing one; the warning of integrators without media; where a shape's
// own MediumInterface is allowed; and determinism across threads.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <string>

#include "agree_within_noise.h"
#include "render_helpers.h"

namespace entropic::test {
namespace {

Image render_text(const std::string& text, int threads = 2) {
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, size_t(threads));
  return render_scene_text(text);
}

// A 32x32 view of a sphere standing on a diffuse floor, lit by a square light above and a dim
// environment: `sphere` is the text between AttributeBegin and its Shape, `before` goes
// before the floor (media definitions).
std::string lit_sphere(const std::string& integrator, const std::string& sphere, int spp,
                       int seed = 0, const std::string& before = "") {
  return fmt::format(R"(
LookAt 0 1.2 4  0 0.6 0  0 1 0
Camera "perspective" "float fov" 40
Film "rgb" "integer xresolution" 32 "integer yresolution" 32
Sampler "sobol" "integer pixelsamples" {} "integer seed" {}
PixelFilter "box"
Integrator "{}" "integer maxdepth" 8
WorldBegin
LightSource "infinite" "rgb L" [ 0.2 0.2 0.2 ]
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 6 6 6 ]
  Shape "trianglemesh" "point3 P" [ -0.5 2.2 -0.5  0.5 2.2 -0.5  0.5 2.2 0.5  -0.5 2.2 0.5 ]
      "integer indices" [ 0 1 2 0 2 3 ]
AttributeEnd
{}
Material "diffuse" "rgb reflectance" [ 0.5 0.5 0.5 ]
Shape "trianglemesh" "point3 P" [ -3 0 -3  3 0 -3  3 0 3  -3 0 3 ] "integer indices" [ 0 1 2 0 2 3 ]
AttributeBegin
  Translate 0 0.7 0
  {}
  Shape "sphere" "float radius" 0.6
AttributeEnd
)",
                     spp, seed, integrator, before, sphere);
}

// A chromatic, forward-scattering interior (a different sigma_t per channel) behind a rough
// boundary.
const char* kSubsurface = R"(Material "subsurface" "float eta" 1.33 "float roughness" 0.05
    "rgb sigma_a" [ 0.1 0.2 0.3 ] "rgb sigma_s" [ 0.8 1.5 2.5 ] "float g" 0.3)";
const char* kMedium = R"(MakeNamedMedium "m" "string type" "homogeneous"
    "rgb sigma_a" [ 0.1 0.2 0.3 ] "rgb sigma_s" [ 0.8 1.5 2.5 ] "float g" 0.3)";
const char* kDielectric = R"(Material "dielectric" "float eta" 1.33 "float roughness" 0.05)";

TEST(Subsurface, IsADielectricAroundAHomogeneousMedium) {
  for (const char* integrator : {"volpath", "bdpt"}) {
    Image subsurface = render_text(lit_sphere(integrator, kSubsurface, 8));
    Image spelled_out = render_text(lit_sphere(
        integrator, std::string("MediumInterface \"m\" \"\"\n") + kDielectric, 8, 0, kMedium));
    EXPECT_TRUE(images_identical(subsurface, spelled_out)) << integrator;
    RGB mean = mean_rgb(subsurface);
    EXPECT_GT(std::min({mean.r, mean.g, mean.b}), 0.01f) << integrator;
  }
}

TEST(Subsurface, BdptAgreesWithVolpath) {
  auto renders = [](const char* integrator, int spp) {
    return Renders{render_text(lit_sphere(integrator, kSubsurface, spp, 1)),
                   render_text(lit_sphere(integrator, kSubsurface, spp, 2))};
  };
  expect_agree_within_noise(renders("volpath", 32), renders("bdpt", 16), 8);
}

// Inside a constant white environment, a sphere whose interior scatters without absorbing
// (behind a smooth boundary, which reflects or transmits every photon) returns all light:
// every pixel sees radiance 1.
TEST(Subsurface, WhiteFurnaceOfANonAbsorbingInterior) {
  for (const char* integrator : {"volpath", "bdpt"}) {
    std::string scene = fmt::format(R"(
LookAt 0 0 4  0 0 0  0 1 0
Camera "perspective" "float fov" 30
Sampler "zsobol" "integer pixelsamples" 64
Integrator "{}" "integer maxdepth" 10000
Film "rgb" "integer xresolution" 16 "integer yresolution" 16
WorldBegin
LightSource "infinite" "rgb L" [ 1 1 1 ]
Material "subsurface" "rgb sigma_a" [ 0 0 0 ] "rgb sigma_s" [ 0.5 1 2 ] "float g" 0.5
Shape "sphere" "float radius" 1
)",
                                    integrator);
    expect_near_rgb(render_text(scene), RGB(1), std::string(integrator) + " white furnace");
  }
}

std::string warnings_of(const std::string& scene) {
  ::testing::internal::CaptureStderr();
  render_text(scene);
  return ::testing::internal::GetCapturedStderr();
}

// Integrators without media render the boundary alone and say so once, at the first shape the
// material fills; the media integrators (the default when none is named) render it silently.
TEST(Subsurface, IntegratorsWithoutMediaWarnOnce) {
  std::string err = warnings_of(lit_sphere("path", kSubsurface, 1));
  EXPECT_NE(err.find("test.pbrt:22:3: warning: integrator 'path' renders only the dielectric "
                     "boundary of \"subsurface\" materials; \"volpath\" and \"bdpt\" render the "
                     "medium inside"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("warning", err.find("warning") + 1), std::string::npos) << err;
  EXPECT_EQ(warnings_of(lit_sphere("volpath", kSubsurface, 1)), "");
  std::string unnamed = lit_sphere("volpath", kSubsurface, 1);
  size_t line = unnamed.find("Integrator");
  unnamed.erase(line, unnamed.find('\n', line) - line);
  EXPECT_EQ(warnings_of(unnamed), "");
}

// A shape in a fog names the fog on both sides: the material's medium takes the inside, so
// the image is bitwise that of the spelled-out interface between the two media. A shape whose
// MediumInterface gives it an interior of its own would have two: an error.
TEST(Subsurface, TakesTheInsideOfAShapeThatBoundsNoMedium) {
  const std::string fog =
      R"(MakeNamedMedium "fog" "string type" "homogeneous" "rgb sigma_a" [ 0.02 0.02 0.02 ]
    "rgb sigma_s" [ 0.05 0.05 0.05 ])";
  Image in_fog = render_text(lit_sphere(
      "volpath", std::string("MediumInterface \"fog\" \"fog\"\n") + kSubsurface, 4, 0, fog));
  Image spelled_out = render_text(
      lit_sphere("volpath", std::string("MediumInterface \"m\" \"fog\"\n") + kDielectric, 4, 0,
                 fog + "\n" + kMedium));
  EXPECT_TRUE(images_identical(in_fog, spelled_out));
  try {
    render_text(lit_sphere("volpath", std::string("MediumInterface \"m\" \"\"\n") + kSubsurface,
                           1, 0, kMedium));
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(),
                 "test.pbrt:24:3: error: the shape's \"subsurface\" material fills it with a "
                 "medium, but its MediumInterface (at test.pbrt:21:3) gives it the interior 'm' "
                 "too; leave the interior empty or the same as the exterior");
  }
}

TEST(Subsurface, OneAndTwoThreadsGiveBitwiseIdenticalImages) {
  for (const char* integrator : {"volpath", "bdpt"}) {
    std::string scene = lit_sphere(integrator, kSubsurface, 4);
    EXPECT_TRUE(images_identical(render_text(scene, 1), render_text(scene, 2))) << integrator;
  }
}

}  // namespace
}  // namespace entropic::test
