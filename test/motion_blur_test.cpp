// Motion blur: a square moving by its own width during the shutter, and a camera moving by
// as much past a still square, each seen from straight above. A point x (in square widths
// from the middle of the motion) is covered for the fraction max(0, 1 - |x|) of the shutter,
// so each pixel's value is that tent at its centre (the tent's corners fall on pixel edges,
// and the pixel mean of a linear function is its centre value). A still scene is unchanged.
#include <gtest/gtest.h>

#include <cmath>

#include "render_helpers.h"

namespace entropic::test {
namespace {

// 32 x 4 pixels over x in [-2, 2] (0.125 wide), y in [-0.25, 0.25]; a white diffuse square
// (albedo 1) under a distant light of irradiance pi reads 1 where it is seen.
std::string scene(const std::string& camera_motion, const std::string& square_motion,
                  const std::string& square) {
  return R"(
TransformTimes 0 1
)" + camera_motion + R"(
LookAt 0 0 5  0 0 0  0 1 0
Camera "orthographic" "float screenwindow" [ -2 2 -0.25 0.25 ]
Film "rgb" "integer xresolution" [ 32 ] "integer yresolution" [ 4 ]
Sampler "zsobol" "integer pixelsamples" [ 256 ]
PixelFilter "box"
Integrator "path" "integer maxdepth" [ 1 ]
WorldBegin
LightSource "distant" "point3 from" [ 0 0 1 ] "point3 to" [ 0 0 0 ] "rgb L" [ 3.14159265 3.14159265 3.14159265 ]
Material "diffuse" "rgb reflectance" [ 1 1 1 ]
AttributeBegin
)" + square_motion + R"(
Shape "trianglemesh" "point3 P" [ )" + square + R"( ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
)";
}

const char* kLeftSquare = "-1 -1 0  0 -1 0  0 1 0  -1 1 0";
const char* kMiddleSquare = "-0.5 -1 0  0.5 -1 0  0.5 1 0  -0.5 1 0";

void expect_tent(const Image& image, const char* what) {
  for (int x = 0; x < 32; ++x) {
    float centre = -2 + 0.125f * (x + 0.5f);
    float expected = std::max(0.0f, 1 - std::abs(centre));
    double mean = 0;
    for (int y = 0; y < 4; ++y) mean += image.at(x, y, 1) / 4.0;
    // 1024 samples per column of pixels: the largest error seen is 0.011.
    EXPECT_NEAR(mean, expected, 0.02) << what << ": pixel " << x << " at x = " << centre;
  }
}

TEST(MotionBlur, AMovingSquareIsBlurredIntoATent) {
  // From [-1, 0] to [0, 1]: the Translate applies to the end transform only.
  expect_tent(render_scene_text(scene("", "ActiveTransform EndTime\nTranslate 1 0 0\n"
                                          "ActiveTransform All",
                                      kLeftSquare)),
              "moving square");
}

TEST(MotionBlur, AMovingCameraBlursAStillSquareAlike) {
  // The camera runs from -0.5 to +0.5 along its x past the square [-0.5, 0.5].
  expect_tent(render_scene_text(scene("ActiveTransform StartTime\nTranslate 0.5 0 0\n"
                                      "ActiveTransform EndTime\nTranslate -0.5 0 0\n"
                                      "ActiveTransform All",
                                      "", kMiddleSquare)),
              "moving camera");
}

TEST(MotionBlur, AStillSceneWithTransformTimesIsUnchanged) {
  // Equal start and end transforms move nothing: no time samples, the same image bitwise.
  Image plain = render_scene_text(scene("", "", kLeftSquare));
  Image timed = render_scene_text(
      scene("ActiveTransform All", "ActiveTransform StartTime\nTranslate 0 0 0\nActiveTransform All",
            kLeftSquare));
  EXPECT_TRUE(images_identical(plain, timed));
  // The unblurred square: 1 over world x in [-1, 0], 0 elsewhere; the image's x runs along
  // world -x (pbrt-v4's LookAt), so pixel 21 (centre 0.6875) sees world x = -0.6875.
  EXPECT_NEAR(plain.at(21, 1, 1), 1, 1e-5f);
  EXPECT_NEAR(plain.at(10, 1, 1), 0, 1e-6f);
}

}  // namespace
}  // namespace entropic::test
