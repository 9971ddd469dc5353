#include "radiosity/gouraud.h"

#include <gtest/gtest.h>

#include "radiosity/test_scenes.h"

namespace entropic {
namespace {

TEST(VertexRadiosity, AveragesAroundVerticesAndHasNoCracksAtTVertices) {
  std::vector<Patch> patches{test::quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0})};
  ElementTree tree(patches);
  int first = tree.subdivide(0);
  int fine = tree.subdivide(first);  // the (s, t) < 1/2 quarter, split again
  for (int k = 0; k < 4; ++k) tree[first + k].radiosity = RGB(float(k + 1));
  for (int k = 0; k < 4; ++k) tree[fine + k].radiosity = RGB(float(10 * (k + 1)));
  VertexRadiosity v(tree);
  // The patch centre is shared by fine child 3 (area 1/16, B 40) and coarse children 1-3
  // (area 1/4, B 2, 3, 4): (40/16 + 9/4) / (1/16 + 3/4) = 5.846...
  float centre = (40.0f / 16 + 9.0f / 4) / (1.0f / 16 + 3.0f / 4);
  EXPECT_NEAR(v.corners(fine + 3)[2].r, centre, 1e-4f);
  // Fine child 1's corner (1/2, 1/4) lies inside coarse child 1's edge from (1/2, 0) to
  // (1/2, 1/2): it takes that edge's interpolation, so both sides agree along the edge.
  int coarse = first + 1;
  for (float t : {0.05f, 0.2f, 0.3f, 0.45f}) {
    // On the coarse side: s = 0 of the coarse element, its t = 2t.
    RGB coarse_side = v.at(coarse, 0, 2 * t);
    // On the fine side: the fine element holding (1/2, t) at its s = 1.
    int f = t < 0.25f ? fine + 1 : fine + 3;
    RGB fine_side = v.at(f, 1, t < 0.25f ? 4 * t : 4 * t - 1);
    EXPECT_NEAR(coarse_side.r, fine_side.r, 1e-4f) << "t = " << t;
  }
}

}  // namespace
}  // namespace entropic
