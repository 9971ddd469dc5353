// An "interface" surface only bounds media: every ray, shadow rays included, goes through it
// as if it were not there. So the floor of test/data/pbrt-v4/interface.pbrt, lit by a disk
// light through an interface quad, renders as without the quad.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render_helpers.h"

namespace entropic::test {
namespace {

// The same samples make the same paths with and without the quad; only the rays' start points
// past it differ by the offset, which moves most pixels by about 1e-4 of their value and, where
// it tips a discrete choice (roulette, the light), one in a few thousand by noise. A quad that
// blocked the light would darken the floor by most of its value.
TEST(Interface, QuadBetweenLightAndFloorChangesNothing) {
  SceneDescription with_quad = read_file_at(
      std::string(ENTROPIC_SOURCE_DIR) + "/test/data/pbrt-v4/interface.pbrt", 48, 48, 16);
  SceneDescription without_quad = with_quad;
  std::erase_if(without_quad.shapes, [&](const ShapeEntity& s) {
    return s.material.index >= 0 && with_quad.materials.at(s.material.index).name == "interface";
  });
  ASSERT_EQ(without_quad.shapes.size() + 1, with_quad.shapes.size());
  Image a = render_description(with_quad), b = render_description(without_quad);
  double difference = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) difference += std::abs(a.at(x, y, 1) - b.at(x, y, 1));
  difference /= double(a.width()) * a.height();
  EXPECT_LE(difference, 1e-3 * mean_rgb(b).g);
}

}  // namespace
}  // namespace entropic::test
