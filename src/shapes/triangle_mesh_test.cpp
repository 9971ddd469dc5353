#include <gtest/gtest.h>

#include "core/sampling.h"
#include "shapes/shape_test_util.h"
#include "shapes/spherical_triangle.h"

namespace entropic {
namespace {

using namespace test;

Parameter P(std::vector<double> v, int line = 2) {
  return number_param(ParamType::Point3, "P", std::move(v), line);
}
Parameter indices(std::vector<double> v, int line = 3) {
  return number_param(ParamType::Integer, "indices", std::move(v), line);
}

// A right triangle in z = 0 wound counter-clockwise seen from +z.
std::vector<double> kTriangle = {0, 0, 0, 2, 0, 0, 0, 2, 0};

TEST(TriangleMesh, InteractionFromBarycentrics) {
  auto g = make_shape("trianglemesh", {P(kTriangle), indices({0, 1, 2})});
  ASSERT_TRUE(g->mesh());
  Ray ray{{0.5f, 0.5f, 3}, {0, 0, -1}};
  SurfaceInteraction si = g->interaction(0, ray, PrimitiveHit{3, 0.25f, 0.25f});
  expect_vec_near(si.p, {0.5f, 0.5f, 0});
  expect_vec_near(si.n, {0, 0, 1});  // cross(p0 - p2, p1 - p2)
  expect_vec_near(si.wo, {0, 0, 1});
  // Default uvs (0,0), (1,0), (1,1): uv = b1 (1,0) + b2 (1,1).
  EXPECT_NEAR(si.uv.x, 0.5f, 1e-6);
  EXPECT_NEAR(si.uv.y, 0.25f, 1e-6);
  // With the default uvs, u = b1 + b2 and v = b2, so p = (2 (u - v), 2 v, 0): dp/du = (2, 0, 0).
  expect_vec_near(si.dpdu, {2, 0, 0});
  EXPECT_NEAR(g->area(0), 2, 1e-6);
}

TEST(TriangleMesh, ReverseOrientationAndShadingNormals) {
  auto rev = make_shape("trianglemesh", {P(kTriangle)}, context(Transform(), true));
  Ray ray{{0.5f, 0.5f, 3}, {0, 0, -1}};
  expect_vec_near(rev->interaction(0, ray, PrimitiveHit{3, 0.2f, 0.2f}).n, {0, 0, -1});
  auto mirrored = make_shape("trianglemesh", {P(kTriangle)}, context(Transform::scale(1, 1, -1)));
  // Mirroring in z keeps the world-space winding normal +z, and pbrt-v4 flips it.
  expect_vec_near(mirrored->interaction(0, ray, PrimitiveHit{3, 0.2f, 0.2f}).n, {0, 0, -1});

  // Shading normals decide the side of the geometric normal.
  Parameter n = number_param(ParamType::Normal3, "N", {0, 0, -1, 0, 0, -1, 0.6, 0, -0.8});
  auto shaded = make_shape("trianglemesh", {P(kTriangle), n});
  SurfaceInteraction si = shaded->interaction(0, ray, PrimitiveHit{3, 0.5f, 0});
  expect_vec_near(si.n, {0, 0, -1});
  expect_vec_near(si.ns, {0, 0, -1});
  SurfaceInteraction sj = shaded->interaction(0, ray, PrimitiveHit{3, 0, 1});
  expect_vec_near(sj.ns, {0.6f, 0, -0.8f});
  auto shaded_rev = make_shape("trianglemesh", {P(kTriangle), n}, context(Transform(), true));
  expect_vec_near(shaded_rev->interaction(0, ray, PrimitiveHit{3, 0.5f, 0}).n, {0, 0, 1});
}

TEST(TriangleMesh, TransformsVerticesAndNormals) {
  Parameter n = number_param(ParamType::Normal3, "N", {1, 0, 1, 1, 0, 1, 1, 0, 1});
  auto g = make_shape("trianglemesh", {P(kTriangle), n},
                      context(Transform::translate({0, 0, 5}) * Transform::scale(1, 2, 1)));
  const TriangleMesh* m = g->mesh();
  expect_vec_near(m->positions[2], {0, 4, 5});
  // A normal (1, 0, 1) stays (1, 0, 1) / sqrt 2 under scaling y.
  expect_vec_near(m->normals[0], {float(1 / std::sqrt(2.0)), 0, float(1 / std::sqrt(2.0))});
  EXPECT_NEAR(g->area(0), 4, 1e-6);
}

TEST(TriangleMesh, ValidationErrorsPointAtParameters) {
  auto err = [](std::vector<Parameter> params) {
    return test::scene_error([&] { make_shape("trianglemesh", params); });
  };
  EXPECT_EQ(err({indices({0, 1, 2})}),
            "s.pbrt:100:5: error: trianglemesh needs vertex positions \"point3 P\"");
  EXPECT_EQ(err({P({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0})}),
            "s.pbrt:100:5: error: trianglemesh needs \"integer indices\" unless \"P\" has "
            "exactly 3 vertices (it has 4)");
  EXPECT_EQ(err({P(kTriangle), indices({0, 1, 2, 0}, 9)}),
            "s.pbrt:9:5: error: \"indices\" has 4 values, which is not a multiple of 3");
  EXPECT_EQ(err({P(kTriangle), indices({0, 1, 3}, 9)}),
            "s.pbrt:9:5: error: \"indices\" has vertex index 3 out of range for 3 vertices "
            "in \"P\"");
  EXPECT_EQ(err({P(kTriangle), number_param(ParamType::Point2, "uv", {0, 0, 1, 1}, 11)}),
            "s.pbrt:11:5: error: \"uv\" has 2 values for 3 vertices in \"P\"");
  EXPECT_EQ(err({P(kTriangle), number_param(ParamType::Normal3, "N", {0, 0, 1}, 12)}),
            "s.pbrt:12:5: error: \"N\" has 1 values for 3 vertices in \"P\"");
  EXPECT_EQ(err({P(kTriangle), number_param(ParamType::Integer, "faceIndices", {0, 1}, 13)}),
            "s.pbrt:13:5: error: \"faceIndices\" has 2 values for 1 triangles");
  EXPECT_EQ(err({P({0, 0, 0, 1}, 14)}),
            "s.pbrt:14:5: error: parameter 'P' needs a multiple of 3 values, has 4");
}

TEST(TriangleMesh, AreaSamplingIsUniform) {
  auto g = make_shape("trianglemesh", {P(kTriangle)});
  PCG32 rng(11, 12);
  const int n = 40000;
  std::vector<int> counts(4);  // the four half-size sub-triangles have equal area
  for (int i = 0; i < n; ++i) {
    ShapeSample s = g->sample(0, test::uniform2(rng));
    ASSERT_NEAR(s.pdf, 0.5f, 1e-6);
    ASSERT_NEAR(s.p.z, 0, 1e-6);
    float x = s.p.x, y = s.p.y;
    int cell = x + y > 2 - 1e-6f ? 3 : x > 1 ? 1 : y > 1 ? 2 : x + y < 1 ? 0 : 3;
    counts[cell]++;
  }
  EXPECT_LT(test::chi_square(counts, {0.25, 0.25, 0.25, 0.25}, n), 16.3);  // 3 dof, 99.9%
}

TEST(SphericalTriangle, SolidAngleOfAnOctant) {
  EXPECT_NEAR(spherical_triangle_area({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), kPiD / 2, 1e-6);
  // Orientation does not matter.
  EXPECT_NEAR(spherical_triangle_area({1, 0, 0}, {0, 0, 1}, {0, 1, 0}), kPiD / 2, 1e-6);
}

// Splits the triangle at its edge midpoints and checks that the spherical sampler puts
// samples in each part in proportion to the part's solid angle.
TEST(SphericalTriangle, SamplingIsUniformInSolidAngle) {
  Point3 ref(0.2f, 0.1f, 0.5f);
  auto g = make_shape("trianglemesh", {P(kTriangle)});
  Point3 p0(0, 0, 0), p1(2, 0, 0), p2(0, 2, 0), m01(1, 0, 0), m12(1, 1, 0), m02(0, 1, 0);
  auto omega = [&](Point3 a, Point3 b, Point3 c) {
    return double(spherical_triangle_area(normalize(a - ref), normalize(b - ref), normalize(c - ref)));
  };
  double total = omega(p0, p1, p2);
  ASSERT_GT(total, 1e-3);
  ASSERT_LT(total, 6);
  std::vector<double> probs = {omega(p0, m01, m02) / total, omega(m01, p1, m12) / total,
                               omega(m02, m12, p2) / total, omega(m01, m12, m02) / total};
  PCG32 rng(13, 14);
  const int n = 40000;
  std::vector<int> counts(4);
  for (int i = 0; i < n; ++i) {
    auto s = g->sample_solid_angle(0, ref, test::uniform2(rng));
    ASSERT_TRUE(s);
    ASSERT_NEAR(s->pdf, 1 / total, 1e-4 / total);
    float x = s->p.x, y = s->p.y;
    ASSERT_GE(x, -1e-4f);
    ASSERT_GE(y, -1e-4f);
    ASSERT_LE(x + y, 2 + 1e-4f);
    int cell = x + y > 2 - 1e-6f ? 3 : x > 1 ? 1 : y > 1 ? 2 : x + y < 1 ? 0 : 3;
    counts[cell]++;
  }
  EXPECT_LT(test::chi_square(counts, probs, n), 16.3);
}

// The solid-angle pdf integrates to one: with uniform area samples,
// E[pdf_sa(p) |cos theta_p| / d^2 * area] = 1. Near (spherical sampling) and far (area sampling).
TEST(SphericalTriangle, SolidAnglePdfIntegratesToOneNearAndFar) {
  auto g = make_shape("trianglemesh", {P(kTriangle)});
  for (Point3 ref : {Point3(0.2f, 0.1f, 0.5f), Point3(0.5f, 0.5f, 100)}) {
    PCG32 rng(15, 16);
    const int n = 100000;
    double integral = 0;
    for (int i = 0; i < n; ++i) {
      ShapeSample s = g->sample(0, test::uniform2(rng));
      Vec3 w = ref - s.p;
      double cos_over_d2 = std::abs(dot(s.n, normalize(w))) / length_squared(w);
      integral += g->pdf_solid_angle(0, ref, hit_at(s)) * cos_over_d2 * g->area(0) / n;
    }
    EXPECT_NEAR(integral, 1, 0.02) << "from z = " << ref.z;
    auto s = g->sample_solid_angle(0, ref, Point2(0.3f, 0.6f));
    ASSERT_TRUE(s);
    EXPECT_NEAR(g->pdf_solid_angle(0, ref, hit_at(*s)), s->pdf, 1e-4 * s->pdf);
  }
}

}  // namespace
}  // namespace entropic
