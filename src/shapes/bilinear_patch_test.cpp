#include <gtest/gtest.h>

#include "shapes/shape_test_util.h"

namespace entropic {
namespace {

using namespace test;

Parameter P(std::vector<double> v) { return number_param(ParamType::Point3, "P", std::move(v)); }

// z = x y over the unit square: p00 p10 p01 p11 with p11 lifted.
const std::vector<double> kSaddle = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1};

std::optional<SurfaceInteraction> hit(const Geometry& g, const Ray& ray) {
  auto h = g.intersect(0, ray, 0);
  if (!h) return std::nullopt;
  return g.interaction(0, ray, *h);
}

TEST(BilinearPatch, PlanarSquare) {
  auto g = make_shape("bilinearmesh", {P({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0})});
  auto a = hit(*g, Ray{{0.3f, 0.6f, 2}, {0, 0, -1}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, 2, 1e-6);
  EXPECT_NEAR(a->uv.x, 0.3f, 1e-6);
  EXPECT_NEAR(a->uv.y, 0.6f, 1e-6);
  EXPECT_NEAR(a->n.z, 1, 1e-6);
  EXPECT_FALSE(hit(*g, Ray{{1.3f, 0.6f, 2}, {0, 0, -1}}));
  EXPECT_NEAR(g->area(0), 1, 1e-6);
  auto rev = make_shape("bilinearmesh", {P({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0})},
                        context(Transform(), true));
  EXPECT_NEAR(hit(*rev, Ray{{0.3f, 0.6f, 2}, {0, 0, -1}})->n.z, -1, 1e-6);
}

TEST(BilinearPatch, CurvedPatchHitIsExact) {
  auto g = make_shape("bilinearmesh", {P(kSaddle)});
  auto a = hit(*g, Ray{{0.5f, 0.25f, 5}, {0, 0, -2}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, (5 - 0.125) / 2, 1e-5);
  EXPECT_NEAR(a->p.z, 0.125f, 1e-5);
  // n = normalize(cross(dp/du, dp/dv)) = normalize(-v, -u, 1).
  Vec3 n = normalize(Vec3(-0.25f, -0.5f, 1));
  EXPECT_NEAR(dot(a->n, n), 1, 1e-5);
  // A ray along the diagonal plane x = y meets z = x^2 where it crosses it.
  auto b = hit(*g, Ray{{0, 0, 0.5f}, {1, 1, 0}});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->p.x, std::sqrt(0.5), 1e-5);
}

TEST(BilinearPatch, AreaAndSamplingDensity) {
  auto g = make_shape("bilinearmesh", {P(kSaddle)});
  // Area of z = x y over the unit square by a fine midpoint rule in double.
  const int n = 1000;
  double exact = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double x = (i + 0.5) / n, y = (j + 0.5) / n;
      exact += std::sqrt(1 + x * x + y * y) / (n * n);
    }
  EXPECT_NEAR(g->area(0), exact, 1e-5);
  PCG32 rng(21, 22);
  double mean_inv_pdf = 0;
  const int samples = 20000;
  for (int i = 0; i < samples; ++i) {
    ShapeSample s = g->sample(0, test::uniform2(rng));
    ASSERT_NEAR(s.p.z, s.p.x * s.p.y, 1e-6);
    ASSERT_NEAR(g->pdf_area(0, hit_at(s)), s.pdf, 1e-4 * s.pdf);
    mean_inv_pdf += 1 / s.pdf / samples;
  }
  EXPECT_NEAR(mean_inv_pdf, exact, 0.01 * exact);
}

TEST(BilinearPatch, IndexErrors) {
  Parameter idx = number_param(ParamType::Integer, "indices", {0, 1, 2}, 4);
  EXPECT_EQ(test::scene_error([&] { make_shape("bilinearmesh", {P(kSaddle), idx}); }),
            "s.pbrt:4:5: error: \"indices\" has 3 values, which is not a multiple of 4");
}

}  // namespace
}  // namespace entropic
