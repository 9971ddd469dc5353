// scenes/office (an MGF office after the thesis' scene A) loads, renders sensibly, and renders
// bit for bit the same after `entropic convert`; an off-centre MGF scene is framed by its camera.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/math.h"
#include "mgf/mgf_importer.h"
#include "mgf/mgf_reader.h"
#include "render_helpers.h"

namespace entropic {
namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(ENTROPIC_SOURCE_DIR) + "/scenes/office/";

// Counted by hand from office.mgf and chair.mgf at 5 divisions per quarter circle:
// 253 quads (506 triangles), the window wall's face with a hole (8), 161 boxes as 4-sided
// prisms (12 each: 1932), 20 cylinders (20 quads: 800), 5 spheres (40 fan triangles + 160
// quads: 1800), 4 cones without apex (160), 5 full rings (20 triangles: 100) and 2 tori
// (400 quads: 1600).
TEST(MgfOffice, TessellatesToTheHandCountedTriangles) {
  MgfScene scene = read_mgf_file(kDir + "office.mgf", FileLoc{});
  EXPECT_EQ(scene.triangles(), 506u + 8 + 1932 + 800 + 1800 + 160 + 100 + 1600);
  // The room's walls bound everything but the sky panel 20 cm behind the window.
  EXPECT_FLOAT_EQ(scene.bounds.min.x, 0);
  EXPECT_FLOAT_EQ(scene.bounds.max.x, 6);
  EXPECT_FLOAT_EQ(scene.bounds.max.y, 5.2f);
  EXPECT_FLOAT_EQ(scene.bounds.max.z, 2.8f);
}

// Four 1.2 x 0.6 m panels (luminance 28 / pi = 8.9), the sky and a bulb light a 6 x 5 x 2.8 m
// room whose surfaces reflect 16-80%; the mean linear luminance measured at 16x12, 4 spp is
// 0.78 (view1, facing the lit window) and 0.50 (view2); the band rules out black or blown out.
TEST(MgfOffice, BothViewsRenderWellExposed) {
  for (const char* view : {"view1.pbrt", "view2.pbrt"}) {
    Image image = test::render_file(kDir + view, 16, 12, 4);
    RGB mean = test::mean_rgb(image);
    float y = 0.2126f * mean.r + 0.7152f * mean.g + 0.0722f * mean.b;
    EXPECT_GT(y, 0.1f) << view;
    EXPECT_LT(y, 1.5f) << view;
  }
}

TEST(MgfOffice, ConvertedSceneRendersIdentically) {
  fs::path dir = test::scratch_dir("entropic-mgf-office-convert");
  std::string out = (dir / "office.pbrt").string();
  test::convert_scene(kDir + "view1.pbrt", out);
  EXPECT_TRUE(test::images_identical(test::render_file(kDir + "view1.pbrt", 16, 12, 4),
                                     test::render_file(out, 16, 12, 4)));
  fs::remove_all(dir);
}

// A two-sided emitter 2 m wide far from x = 0, seen head-on: the centre pixel sees only it, a
// corner pixel sees nothing. (The camera's handedness flip once mirrored the world about
// x = 0 and lost such scenes.) The automatic exposure shows the mean radiance, here half the
// panel's (its power leaves both sides of it: Phi / (pi A) = 2 ed / (pi K)), as 0.18.
TEST(MgfCamera, LookAtFramesAnOffCentreScene) {
  fs::path dir = test::scratch_dir("entropic-mgf-off-centre");
  std::string path = (dir / "panel.mgf").string();
  std::ofstream(path) << "m glow =\n\ted 10\n"
                         "v a =\n\tp 2 5 0\nv b =\n\tp 4 5 0\nv c =\n\tp 4 5 2\nv d =\n\tp 2 5 2\n"
                         "f a b c d\n";
  ImportOptions options;
  options.look_at = ImportOptions::LookAt{Point3(3, 0, 1), Point3(3, 5, 1), Vec3(0, 0, 1)};
  options.fov = 60;
  Image image = test::render_file(path, 9, 9, 4, options);
  EXPECT_NEAR(image.at(4, 4, 0), 0.09, 1e-5);
  EXPECT_NEAR(image.at(4, 4, 1), 0.09, 1e-5);
  EXPECT_EQ(image.at(0, 0, 0), 0.0f);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace entropic
