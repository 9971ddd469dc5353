// The spherical camera under a constant environment: every direction of the sphere sees the
// same radiance, so every pixel of both mappings is exactly that radiance.
#include <gtest/gtest.h>

#include "render_helpers.h"

namespace entropic::test {
namespace {

TEST(SphericalCamera, AConstantSkyIsTheSameInEveryPixel) {
  for (const char* mapping : {"equalarea", "equirectangular"}) {
    Image image = render_scene_text(std::string(R"(
Camera "spherical" "string mapping" ")") + mapping + R"("
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
Sampler "independent" "integer pixelsamples" [ 2 ]
WorldBegin
LightSource "infinite" "rgb L" [ 0.25 0.5 0.75 ]
)");
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        ASSERT_NEAR(image.at(x, y, 0), 0.25f, 1e-6f) << mapping << " " << x << "," << y;
        ASSERT_NEAR(image.at(x, y, 2), 0.75f, 1e-6f) << mapping << " " << x << "," << y;
      }
  }
}

}  // namespace
}  // namespace entropic::test
