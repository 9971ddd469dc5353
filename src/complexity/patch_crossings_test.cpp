#include "complexity/patch_crossings.h"

#include <gtest/gtest.h>

#include <cmath>

#include "complexity/test_scenes.h"

namespace entropic {
namespace {

// Three unit squares at z = 1, 2, 3 with normals +z; the middle one `one_sided`.
std::vector<Patch> stack(bool one_sided) {
  std::vector<Patch> squares;
  for (float z : {1.0f, 2.0f, 3.0f})
    squares.push_back(test::quad({0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}));
  PatchScene scene(squares, {false, one_sided, false});
  return scene.patches();
}

// A line up the stack arrives at each square's back and leaves from its front, at |cos| of
// its slope; the one-sided square's back is left out, and a line down meets its front.
TEST(PatchCrossings, SidesInOrderAlongTheLine) {
  for (bool one_sided : {false, true}) {
    std::vector<Patch> patches = stack(one_sided);
    PatchCrossings scene(patches);
    Vec3 up = normalize(Vec3(0.1f, 0.2f, 1));
    std::vector<Crossing> found;
    scene.crossings({{0.3f, 0.25f, 0}, up, 0, kInfinity}, &found);  // clear of edges, diagonals
    ASSERT_EQ(found.size(), one_sided ? 2u : 3u);
    for (size_t k = 0; k < found.size(); ++k) {
      int square = one_sided && k == 1 ? 2 : int(k);
      const Patch& front = patches[size_t(one_sided && square == 2 ? 3 : 2 * square)];
      EXPECT_EQ(found[k].leaving, &front - patches.data());
      EXPECT_EQ(found[k].arrival, front.twin);
      EXPECT_NEAR(found[k].t, float(square + 1) / up.z, 1e-5f);
      EXPECT_NEAR(found[k].cosine, up.z, 1e-6f);
      EXPECT_NEAR(found[k].p.z, float(square + 1), 1e-5f);
    }
    scene.crossings({{0.6f, 0.85f, 4}, -up, 0, kInfinity}, &found);
    ASSERT_EQ(found.size(), 3u);
    EXPECT_EQ(found[1].arrival, 2);  // the middle square's front
    EXPECT_EQ(found[1].leaving, one_sided ? -1 : 3);
  }
}

}  // namespace
}  // namespace entropic
