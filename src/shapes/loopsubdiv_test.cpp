#include <gtest/gtest.h>

#include "shapes/shape_test_util.h"

namespace entropic {
namespace {

using namespace test;

// A regular octahedron, every face wound counter-clockwise seen from outside.
std::vector<Parameter> octahedron(int levels) {
  return {number_param(ParamType::Integer, "levels", {double(levels)}),
          number_param(ParamType::Point3, "P", {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1}),
          number_param(ParamType::Integer, "indices",
                       {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5})};
}

TEST(LoopSubdiv, RefinedCountsFollowLoopsRule) {
  // Each step: V' = V + E, E' = 2E + 3F, F' = 4F; the octahedron starts at 6, 12, 8.
  size_t v = 6, e = 12, f = 8;
  for (int level = 0; level <= 3; ++level) {
    auto g = make_shape("loopsubdiv", octahedron(level));
    EXPECT_EQ(g->mesh()->positions.size(), v) << "level " << level;
    EXPECT_EQ(g->primitive_count(), f) << "level " << level;
    size_t v2 = v + e, e2 = 2 * e + 3 * f, f2 = 4 * f;
    v = v2, e = e2, f = f2;
  }
}

TEST(LoopSubdiv, LimitSurfaceIsSmoothConvexAndOutward) {
  auto g = make_shape("loopsubdiv", octahedron(3));
  const TriangleMesh& m = *g->mesh();
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    ASSERT_NEAR(length(m.normals[i]), 1, 1e-5);
    ASSERT_GT(dot(m.normals[i], normalize(m.positions[i])), 0.8f);
    ASSERT_LT(length(m.positions[i]), 1.0f);  // inside the control polyhedron
  }
  // The limit point of a valence-4 vertex v with neighbours summing to zero is
  // (1 - 4 chi) v, chi = 1 / (3 / (8 beta) + 4), beta = (5/8 - (3/8 + cos(pi / 2) / 4)^2) / 4.
  double beta = (5.0 / 8 - 9.0 / 64) / 4, chi = 1 / (3 / (8 * beta) + 4);
  float limit_x = float(1 - 4 * chi);
  bool found = false;
  for (const Point3& p : m.positions)
    found |= distance(p, Point3(limit_x, 0, 0)) < 1e-5f;
  EXPECT_TRUE(found) << "no vertex at the limit point x = " << limit_x;
  // The winding-based geometric normal agrees with the limit normals: outward.
  for (size_t t = 0; t < g->primitive_count(); ++t) {
    SurfaceInteraction si = g->interaction(int(t), Ray{{0, 0, 0}, {0, 0, 1}}, {1, 0.3f, 0.3f});
    ASSERT_GT(dot(si.n, si.p), 0);
    ASSERT_GT(dot(si.n, si.ns), 0.95f);
  }
}

TEST(LoopSubdiv, AreaConvergesWithLevels) {
  double a2 = make_shape("loopsubdiv", octahedron(2))->total_area();
  double a3 = make_shape("loopsubdiv", octahedron(3))->total_area();
  double a4 = make_shape("loopsubdiv", octahedron(4))->total_area();
  EXPECT_LT(std::abs(a4 - a3), 0.5 * std::abs(a3 - a2));
  EXPECT_GT(a4, a3);  // inscribed polygons of a convex surface grow towards it
}

TEST(LoopSubdiv, OpenPlanarMeshStaysPlanarWithBoundary) {
  auto g = make_shape("loopsubdiv",
                      {number_param(ParamType::Point3, "P", {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}),
                       number_param(ParamType::Integer, "indices", {0, 1, 2, 0, 2, 3})});
  const TriangleMesh& m = *g->mesh();
  for (size_t i = 0; i < m.positions.size(); ++i) {
    ASSERT_NEAR(m.positions[i].z, 0, 1e-6);
    ASSERT_NEAR(m.normals[i].z, 1, 1e-5);
  }
}

TEST(LoopSubdiv, Errors) {
  auto params = octahedron(-1);
  params[0].loc = test_loc(3);
  EXPECT_EQ(test::scene_error([&] { make_shape("loopsubdiv", params); }),
            "s.pbrt:3:5: error: loopsubdiv \"levels\" must be in [0, 8], not -1");
  EXPECT_EQ(test::scene_error([&] {
              make_shape("loopsubdiv", {number_param(ParamType::Point3, "P", {0, 0, 0, 1, 0, 0, 0, 1, 0})});
            }),
            "s.pbrt:100:5: error: loopsubdiv needs \"integer indices\"");
}

}  // namespace
}  // namespace entropic
