#include <gtest/gtest.h>

#include "core/sampling.h"
#include "shapes/shape_test_util.h"

namespace entropic {
namespace {

using namespace test;

// Intersects and builds the hit record, as the Embree scene does.
std::optional<SurfaceInteraction> hit(const Geometry& g, const Ray& ray) {
  auto h = g.intersect(0, ray, 0);
  if (!h) return std::nullopt;
  return g.interaction(0, ray, *h);
}

TEST(Sphere, HitsAtHandComputedPointsWithOutwardNormals) {
  auto s = make_shape("sphere", {float_param("radius", 2)});
  auto a = hit(*s, Ray{{0, 0, -5}, {0, 0, 1}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, 3, 1e-6);
  expect_vec_near(a->n, {0, 0, -1});
  // Unnormalised direction: t is in units of d. x = 1 meets z = -sqrt(3).
  auto b = hit(*s, Ray{{1, 0, -5}, {0, 0, 2}});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->t, (5 - std::sqrt(3.0)) / 2, 1e-6);
  expect_vec_near(b->p, {1, 0, -float(std::sqrt(3.0))});
  expect_vec_near(b->n, {0.5f, 0, -float(std::sqrt(3.0)) / 2});
  // pbrt-v4's (u, v): phi = 0; theta = 5 pi / 6 between theta(zmin) = pi and theta(zmax) = 0.
  EXPECT_NEAR(b->uv.x, 0, 1e-6);
  EXPECT_NEAR(b->uv.y, 1.0 / 6, 1e-5);
  // From inside, the far side; still the outward normal.
  auto c = hit(*s, Ray{{0, 0, 0}, {0, 1, 0}});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->t, 2, 1e-6);
  expect_vec_near(c->n, {0, 1, 0});
  EXPECT_FALSE(hit(*s, Ray{{2.01f, 0, -5}, {0, 0, 1}}));
  EXPECT_FALSE(hit(*s, Ray{{0, 0, -5}, {0, 0, 1}, 2.9f}));  // tmax before the sphere
}

TEST(Sphere, DistantRayKeepsPrecision) {
  auto s = make_shape("sphere", {float_param("radius", 1)});
  auto a = hit(*s, Ray{{0, 0.5f, -1e5f}, {0, 0, 1}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->p.z, -std::sqrt(0.75), 1e-5);
}

TEST(Sphere, PartialSphereClipsInZAndPhi) {
  auto lower = make_shape("sphere", {float_param("radius", 2), float_param("zmax", 0)});
  auto a = hit(*lower, Ray{{0, 0, 5}, {0, 0, -1}});  // the top is cut away
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, 7, 1e-6);
  expect_vec_near(a->n, {0, 0, -1});
  EXPECT_NEAR(a->uv.y, 0, 1e-6);  // v = 0 at zmin = -2

  auto quarter = make_shape("sphere", {float_param("radius", 2), float_param("phimax", 90)});
  auto b = hit(*quarter, Ray{{-5, 0.5f, 0.5f}, {1, 0, 0}});  // phi near pi is cut away
  ASSERT_TRUE(b);
  EXPECT_GT(b->p.x, 0);
  auto c = hit(*quarter, Ray{{-5, -0.5f, 0.5f}, {1, 0, 0}});  // both hits at phi > 90 degrees
  EXPECT_FALSE(c);
  auto d = hit(*quarter, Ray{{0.3f, 0.3f, 5}, {0, 0, -1}});
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->uv.x, 0.5, 1e-5);  // phi = 45 degrees of 90
}

TEST(Sphere, ReverseOrientationAndMirroringFlipNormalsAsPbrtDoes) {
  auto rev = make_shape("sphere", {}, context(Transform(), true));
  expect_vec_near(hit(*rev, Ray{{0, 0, -5}, {0, 0, 1}})->n, {0, 0, 1});
  // pbrt-v4 flips quadric normals when the transform swaps handedness...
  auto mirrored = make_shape("sphere", {}, context(Transform::scale(-1, 1, 1)));
  expect_vec_near(hit(*mirrored, Ray{{0, 0, -5}, {0, 0, 1}})->n, {0, 0, 1});
  // ...and the two flips cancel.
  auto both = make_shape("sphere", {}, context(Transform::scale(-1, 1, 1), true));
  expect_vec_near(hit(*both, Ray{{0, 0, -5}, {0, 0, 1}})->n, {0, 0, -1});
}

TEST(Sphere, TransformedSphere) {
  Transform t = Transform::translate({1, 2, 3}) * Transform::scale(2, 2, 2);
  auto s = make_shape("sphere", {}, context(t));
  auto a = hit(*s, Ray{{1, 2, -10}, {0, 0, 1}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, 11, 1e-5);
  expect_vec_near(a->p, {1, 2, 1});
  expect_vec_near(a->n, {0, 0, -1});
  EXPECT_NEAR(s->area(0), 4 * kPiD * 4, 1e-4);
  Bounds3 b = s->bounds();
  expect_vec_near(b.min, {-1, 0, 1});
  expect_vec_near(b.max, {3, 4, 5});
}

TEST(Sphere, AreaOfZonesAndSpheroids) {
  auto zone = make_shape("sphere", {float_param("radius", 2), float_param("zmin", -1),
                                    float_param("zmax", 1.5), float_param("phimax", 180)});
  EXPECT_NEAR(zone->area(0), kPiD * 2 * 2.5, 1e-5);
  // An oblate spheroid (a = 2, c = 1): S = 2 pi a^2 (1 + (1 - e^2) / e atanh(e)).
  auto spheroid = make_shape("sphere", {}, context(Transform::scale(2, 2, 1)));
  double e = std::sqrt(0.75);
  double exact = 2 * kPiD * 4 * (1 + (1 - e * e) / e * std::atanh(e));
  EXPECT_NEAR(spheroid->area(0), exact, 1e-3 * exact);
}

TEST(Sphere, UniformAreaSamplingFollowsArchimedes) {
  auto s = make_shape("sphere", {float_param("radius", 1.5)});
  PCG32 rng(1, 2);
  const int n = 40000, bins = 10;
  std::vector<int> counts(bins);
  double mean_z = 0;
  for (int i = 0; i < n; ++i) {
    ShapeSample ss = s->sample(0, test::uniform2(rng));
    ASSERT_NEAR(length(ss.p), 1.5f, 1e-5);
    ASSERT_NEAR(dot(ss.n, ss.p / 1.5f), 1, 1e-5);
    ASSERT_NEAR(ss.pdf, 1 / (4 * kPiD * 2.25), 1e-6);
    mean_z += ss.p.z / n;
    counts[std::min(bins - 1, int((ss.p.z + 1.5f) / 3 * bins))]++;
  }
  EXPECT_NEAR(mean_z, 0, 0.02);
  // z is uniform on [-r, r]; 9 degrees of freedom, 99.9% quantile 27.9.
  EXPECT_LT(test::chi_square(counts, std::vector<double>(bins, 1.0 / bins), n), 27.9);
}

TEST(Sphere, SpheroidSamplingPdfMatchesItsArea) {
  // Uniform object-space sampling has a varying world density; 1 / pdf averages to the area.
  auto s = make_shape("sphere", {}, context(Transform::scale(2, 2, 1)));
  PCG32 rng(3, 4);
  const int n = 20000;
  double mean_inv_pdf = 0;
  for (int i = 0; i < n; ++i) {
    ShapeSample ss = s->sample(0, test::uniform2(rng));
    ASSERT_NEAR(s->pdf_area(0, hit_at(ss)), ss.pdf, 1e-4 * ss.pdf);
    mean_inv_pdf += 1 / ss.pdf / n;
  }
  EXPECT_NEAR(mean_inv_pdf, s->area(0), 0.01 * s->area(0));
}

TEST(Sphere, ConeSamplingCoversTheSubtendedSolidAngle) {
  Transform t = Transform::translate({0, 0, 4}) * Transform::scale(1.5f, 1.5f, 1.5f);
  auto s = make_shape("sphere", {}, context(t));
  Point3 ref(0.5f, -0.5f, 0);
  double d = std::sqrt(16.5), r = 1.5;
  double omega = 2 * kPiD * (1 - std::sqrt(1 - r * r / (d * d)));
  PCG32 rng(5, 6);
  for (int i = 0; i < 2000; ++i) {
    auto ss = s->sample_solid_angle(0, ref, test::uniform2(rng));
    ASSERT_TRUE(ss);
    ASSERT_NEAR(ss->pdf, 1 / omega, 1e-4 / omega);
    ASSERT_NEAR(distance(ss->p, Point3(0, 0, 4)), 1.5f, 1e-4);
    ASSERT_GT(dot(ss->n, ref - ss->p), 0);  // on the visible side
  }
  // The pdf integrates to one over the directions that reach the sphere.
  const int n = 100000;
  double integral = 0;
  for (int i = 0; i < n; ++i) {
    Ray ray{ref, sample_uniform_sphere(test::uniform2(rng))};
    if (auto si = hit(*s, ray)) integral += s->pdf_solid_angle(0, ref, *si) * 4 * kPiD / n;
  }
  EXPECT_NEAR(integral, 1, 0.02);
}

TEST(Sphere, ConeSamplingOfAVeryDistantSphere) {
  auto s = make_shape("sphere", {}, context(Transform::translate({0, 0, 1e4f})));
  auto ss = s->sample_solid_angle(0, Point3(0, 0, 0), Point2(0.3f, 0.7f));
  ASSERT_TRUE(ss);
  EXPECT_NEAR(ss->pdf * kPiD * 1e-8, 1, 1e-3);  // omega = pi r^2 / d^2 to first order
  EXPECT_NEAR(distance(ss->p, Point3(0, 0, 1e4f)), 1, 2e-3);
}

TEST(Disk, HitsAnnulusAndPhiCut) {
  auto disk = make_shape("disk", {float_param("height", 1), float_param("radius", 2),
                                  float_param("innerradius", 1), float_param("phimax", 90)});
  auto a = hit(*disk, Ray{{1.2f, 0.5f, 5}, {0, 0, -2}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, 2, 1e-6);
  expect_vec_near(a->p, {1.2f, 0.5f, 1});
  expect_vec_near(a->n, {0, 0, 1});
  EXPECT_NEAR(a->uv.y, (2 - 1.3) / (2 - 1), 1e-5);  // v = (radius - r) / (radius - inner)
  EXPECT_NEAR(a->uv.x, std::atan2(0.5, 1.2) / (kPiD / 2), 1e-5);
  EXPECT_FALSE(hit(*disk, Ray{{0.5f, 0.2f, 5}, {0, 0, -1}}));   // in the hole
  EXPECT_FALSE(hit(*disk, Ray{{2.1f, 0.2f, 5}, {0, 0, -1}}));   // outside
  EXPECT_FALSE(hit(*disk, Ray{{-1.2f, 0.5f, 5}, {0, 0, -1}}));  // phi > 90 degrees
  EXPECT_FALSE(hit(*disk, Ray{{1.2f, 0.5f, 5}, {1, 0, 0}}));    // parallel
  EXPECT_NEAR(disk->area(0), (kPiD / 2) / 2 * (4 - 1), 1e-5);
  auto rev = make_shape("disk", {}, context(Transform(), true));
  expect_vec_near(hit(*rev, Ray{{0.1f, 0, 1}, {0, 0, -1}})->n, {0, 0, -1});
}

TEST(Disk, AnnulusSamplingIsUniformByArea) {
  auto disk = make_shape("disk", {float_param("radius", 2), float_param("innerradius", 1)});
  PCG32 rng(7, 8);
  const int n = 40000, bins = 8;
  std::vector<int> counts(bins);
  std::vector<double> probs(bins);
  for (int b = 0; b < bins; ++b) {  // rings of equal width: probability ~ r^2 differences
    double r0 = 1 + double(b) / bins, r1 = 1 + double(b + 1) / bins;
    probs[b] = (r1 * r1 - r0 * r0) / 3;
  }
  for (int i = 0; i < n; ++i) {
    ShapeSample ss = disk->sample(0, test::uniform2(rng));
    float r = std::hypot(ss.p.x, ss.p.y);
    ASSERT_GE(r, 1 - 1e-5f);
    ASSERT_LE(r, 2 + 1e-5f);
    ASSERT_NEAR(ss.pdf, 1 / (3 * kPiD), 1e-6);
    counts[std::min(bins - 1, int((r - 1) * bins))]++;
  }
  EXPECT_LT(test::chi_square(counts, probs, n), 24.3);  // 7 dof, 99.9%
}

TEST(Disk, AreaSampledSolidAnglePdfIntegratesToOne) {
  auto disk = make_shape("disk", {float_param("radius", 1)},
                         context(Transform::translate({0.3f, 0, 1})));
  Point3 ref(0, 0, 0);
  PCG32 rng(9, 10);
  const int n = 200000;
  double integral = 0;
  for (int i = 0; i < n; ++i) {
    Ray ray{ref, sample_uniform_sphere(test::uniform2(rng))};
    if (auto si = hit(*disk, ray)) integral += disk->pdf_solid_angle(0, ref, *si) * 4 * kPiD / n;
  }
  EXPECT_NEAR(integral, 1, 0.02);
  auto ss = disk->sample_solid_angle(0, ref, Point2(0.4f, 0.6f));
  ASSERT_TRUE(ss);
  EXPECT_NEAR(disk->pdf_solid_angle(0, ref, hit_at(*ss)), ss->pdf, 1e-4 * ss->pdf);
}

TEST(Cylinder, HitsFromOutsideAndInside) {
  auto cyl = make_shape("cylinder", {});
  auto a = hit(*cyl, Ray{{-5, 0, 0.5f}, {10, 0, 0}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, 0.4, 1e-6);
  expect_vec_near(a->n, {-1, 0, 0});
  EXPECT_NEAR(a->uv.x, 0.5, 1e-6);   // phi = pi
  EXPECT_NEAR(a->uv.y, 0.75, 1e-6);  // (0.5 - (-1)) / 2
  auto b = hit(*cyl, Ray{{0, 0, 0}, {0, 1, 0}});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->t, 1, 1e-6);
  expect_vec_near(b->n, {0, 1, 0});
  EXPECT_FALSE(hit(*cyl, Ray{{-5, 0, 1.5f}, {1, 0, 0}}));  // above zmax
  EXPECT_FALSE(hit(*cyl, Ray{{0, 0, 5}, {0, 0, -1}}));     // along the axis
  EXPECT_NEAR(cyl->area(0), 4 * kPiD, 1e-5);

  auto half = make_shape("cylinder",
                         {float_param("phimax", 180), float_param("zmin", 0), float_param("zmax", 2)});
  auto c = hit(*half, Ray{{0, -5, 1}, {0, 1, 0}});  // y < 0 is cut away: the far wall
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->t, 6, 1e-6);
  expect_vec_near(c->n, {0, 1, 0});
  EXPECT_NEAR(half->area(0), kPiD * 2, 1e-5);
}

TEST(Cylinder, StretchedCylinderArea) {
  // Scaling along the axis is not a similarity: the area comes from the quadrature.
  auto cyl = make_shape("cylinder", {}, context(Transform::scale(1, 1, 3)));
  EXPECT_NEAR(cyl->area(0), 12 * kPiD, 1e-3);
  auto wide = make_shape("cylinder", {}, context(Transform::scale(2, 2, 1)));
  EXPECT_NEAR(wide->area(0), 8 * kPiD, 1e-3);
}

TEST(Quadrics, ParameterErrorsPointAtTheParameter) {
  EXPECT_EQ(test::scene_error([] { make_shape("sphere", {number_param(ParamType::Float, "radius", {-1}, 4)}); }),
            "s.pbrt:4:5: error: sphere \"radius\" must be positive");
  EXPECT_EQ(test::scene_error([] {
              make_shape("disk", {number_param(ParamType::Float, "innerradius", {3}, 6)});
            }),
            "s.pbrt:6:5: error: disk \"innerradius\" must be in [0, radius) (radius is 1)");
  EXPECT_EQ(test::scene_error([] { make_shape("cylinder", {number_param(ParamType::Float, "height", {1}, 8)}); }),
            "s.pbrt:8:5: error: unknown parameter 'height' for shape 'cylinder'; valid "
            "parameters: \"float radius\", \"float zmin\", \"float zmax\", \"float phimax\", "
            "\"float texture alpha\", \"bool onesided\"");
}

}  // namespace
}  // namespace entropic
