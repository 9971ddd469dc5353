#include <gtest/gtest.h>

#include <cmath>

#include "lights/lambert_test_util.h"
#include "lights/light.h"
#include "lights/test_support.h"
#include "shapes/shape.h"
#include "shapes/shape_test_util.h"

namespace entropic {
namespace {

// Parallelograms corner + s e1 + t e2, one per primitive, with the normal cross(e1, e2): a
// Geometry independent of the shapes module's plugins, sampled uniformly by area.
class TestQuads final : public Geometry {
 public:
  struct Quad {
    Point3 corner;
    Vec3 e1, e2;
  };
  explicit TestQuads(std::vector<Quad> quads) : quads_(std::move(quads)) {}

  size_t primitive_count() const override { return quads_.size(); }
  Bounds3 bounds() const override {
    Bounds3 b;
    for (const Quad& q : quads_)
      for (Point3 p : {q.corner, q.corner + q.e1, q.corner + q.e2, q.corner + q.e1 + q.e2})
        b.expand(p);
    return b;
  }
  std::optional<PrimitiveHit> intersect(int prim, const Ray& ray, float tmin) const override {
    const Quad& q = quads_[prim];
    Normal3 n = normal(prim);
    float t = dot(q.corner - ray.o, n) / dot(ray.d, n);
    if (!(t > tmin && t < ray.tmax)) return std::nullopt;
    Vec3 d = ray.at(t) - q.corner;
    float s = dot(d, q.e1) / length_squared(q.e1), v = dot(d, q.e2) / length_squared(q.e2);
    if (s < 0 || s > 1 || v < 0 || v > 1) return std::nullopt;
    return PrimitiveHit{t, s, v};
  }
  SurfaceInteraction interaction(int prim, const Ray& ray, const PrimitiveHit& hit) const override {
    SurfaceInteraction si;
    si.p = ray.at(hit.t);
    si.t = hit.t;
    si.n = si.ns = normal(prim);
    si.dpdu = quads_[prim].e1;
    si.uv = {hit.u, hit.v};
    si.wo = -normalize(ray.d);
    return si;
  }
  float area(int prim) const override {
    return length(cross(quads_[prim].e1, quads_[prim].e2));
  }
  ShapeSample sample(int prim, Point2 u) const override {
    const Quad& q = quads_[prim];
    return ShapeSample{q.corner + q.e1 * u.x + q.e2 * u.y, normal(prim), u, 1 / area(prim)};
  }
  std::optional<ShapeSample> sample_solid_angle(int prim, const Point3& ref,
                                                Point2 u) const override {
    ShapeSample s = sample(prim, u);
    float cos = abs_dot(s.n, normalize(s.p - ref));
    if (cos == 0) return std::nullopt;
    s.pdf = distance_squared(ref, s.p) / (cos * area(prim));
    return s;
  }
  float pdf_solid_angle(int prim, const Point3& ref, const SurfaceInteraction& hit) const override {
    float cos = abs_dot(hit.n, normalize(hit.p - ref));
    return cos == 0 ? 0 : distance_squared(ref, hit.p) / (cos * area(prim));
  }

 private:
  Normal3 normal(int prim) const {
    return normalize(cross(quads_[prim].e1, quads_[prim].e2));
  }
  std::vector<Quad> quads_;
};

// The square [-1,1]^2 at z = 1, facing down (normal -z).
std::shared_ptr<const TestQuads> ceiling() {
  return std::make_shared<TestQuads>(
      std::vector<TestQuads::Quad>{{{-1, -1, 1}, {0, 2, 0}, {2, 0, 0}}});
}

std::shared_ptr<Light> make_area_light(std::shared_ptr<const Geometry> g, int prim,
                                       std::vector<Parameter> params,
                                       std::shared_ptr<const Texture> alpha = nullptr) {
  ParamDict dict(std::move(params));
  return area_light_registry().create("diffuse", dict,
                                      AreaLightContext{g, prim, {}, "", std::move(alpha),
                                                       g->total_area()},
                                      {});
}

LightSampleContext at(const Point3& p, const Normal3& n = {}) { return {p, n, n}; }

TEST(DiffuseAreaLight, SampledDirectionsFollowPdfLi) {
  auto quad = ceiling();
  auto light = make_area_light(quad, 0, {number_param(ParamType::RGB, "L", {1, 2, 3})});
  LightSampleContext ctx = at({0.3f, -0.2f, -0.5f});
  auto hit_pdf = [&](const Vec3& w) {
    Ray ray{ctx.p, w};
    auto hit = quad->intersect(0, ray, 0);
    if (!hit) return 0.0f;
    SurfaceInteraction si = quad->interaction(0, ray, *hit);
    return light->pdf_li(ctx, w, &si);
  };
  int mismatched = 0;
  auto sample = [&](Point2 u) -> std::optional<Vec3> {
    auto ls = light->sample_li(ctx, u);
    if (!ls) return std::nullopt;
    if (std::abs(ls->pdf - hit_pdf(ls->wi)) > 1e-3f * ls->pdf) ++mismatched;
    return ls->wi;
  };
  test::DirectionTest t = test::direction_chi_square(sample, hit_pdf, 200000, Frame(), 32, 64, 20);
  EXPECT_GT(t.p_value, 0.01);
  EXPECT_NEAR(t.pdf_integral, 1, 5e-3);
  EXPECT_EQ(t.lost, 0);
  EXPECT_EQ(mismatched, 0);
}

TEST(DiffuseAreaLight, EstimatesTheAnalyticIrradianceBelowASquare) {
  // A unit-radiance 2x2 square at height 1 above the point: four corner rectangles of the
  // differential-area-to-parallel-rectangle form factor give E = 4 atan(1/sqrt 2) / sqrt 2.
  auto light = make_area_light(ceiling(), 0, {number_param(ParamType::Float, "scale", {3})});
  LightSampleContext ctx = at({0, 0, 0}, {0, 0, 1});
  PCG32 rng(1, 2);
  double sum = 0;
  int n = 100000;
  for (int i = 0; i < n; ++i) {
    auto ls = light->sample_li(ctx, {rng.uniform(), rng.uniform()});
    ASSERT_TRUE(ls);
    sum += ls->L.g * dot(ls->wi, ctx.n) / ls->pdf;
  }
  double expected = 3 * 4 * std::atan(1 / std::sqrt(2.0)) / std::sqrt(2.0);
  EXPECT_NEAR(sum / n, expected, 0.01 * expected);
}

// Lambert's formula agrees with the closed form of the square above.
TEST(DiffuseAreaLight, LambertsFormulaGivesTheSquaresIrradiance) {
  std::vector<Point3> square = {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  EXPECT_NEAR(test::projected_solid_angle({0, 0, 0}, {0, 0, 1}, square),
              4 * std::atan(1 / std::sqrt(2.0)) / std::sqrt(2.0), 1e-6);
}

// Real triangle lights (the trianglemesh plugin's geometry), facing the lit point: a large one
// close by (sampled by solid angle, Arvo's method), a small one far away (sampled by area) and
// a tilted one seen from a tilted surface. Their sampled irradiance estimates match Lambert's
// formula within 1% (the estimates' standard errors are below 0.1% at 100,000 samples), and each
// sample's pdf is the one pdf_li() gives MIS for the same point.
TEST(DiffuseAreaLight, TriangleLightsGiveLambertsIrradiance) {
  struct Case {
    std::vector<Point3> triangle;  // wound so that its normal faces the origin
    Vec3 n;                        // the lit surface's normal at the origin
    float L;
  };
  const Case cases[] = {
      {{{-1.5f, -1, 0.5f}, {0, 2, 0.7f}, {1.5f, -1, 0.5f}}, {0, 0, 1}, 2},
      {{{2, 1, 5}, {2, 1.2f, 4.9f}, {2.2f, 1, 5.05f}}, {0, 0, 1}, 300},
      {{{1, -1, 0.3f}, {0.5f, 0, 1.5f}, {1, 1, 0.3f}}, normalize(Vec3(0.5f, 0, 1)), 5},
  };
  for (const Case& c : cases) {
    std::vector<double> P;
    for (const Point3& p : c.triangle) P.insert(P.end(), {p.x, p.y, p.z});
    auto triangle = test::make_shape("trianglemesh", {number_param(ParamType::Point3, "P", P)});
    auto light = make_area_light(triangle, 0, {number_param(ParamType::RGB, "L", {c.L, c.L, c.L})});
    LightSampleContext ctx = at({0, 0, 0}, Normal3(c.n));
    Normal3 facing(normalize(cross(c.triangle[1] - c.triangle[0], c.triangle[2] - c.triangle[0])));
    PCG32 rng(3, 4);
    double sum = 0;
    int n = 100000, mismatched = 0;
    for (int i = 0; i < n; ++i) {
      auto ls = light->sample_li(ctx, {rng.uniform(), rng.uniform()});
      ASSERT_TRUE(ls);
      sum += ls->L.g * dot(ls->wi, c.n) / ls->pdf;
      SurfaceInteraction hit;
      hit.p = ls->p_light;
      hit.n = facing;
      if (std::abs(light->pdf_li(ctx, ls->wi, &hit) - ls->pdf) > 1e-3f * ls->pdf) ++mismatched;
    }
    double expected = c.L * test::projected_solid_angle({0, 0, 0}, c.n, c.triangle);
    EXPECT_NEAR(sum / n, expected, 0.01 * expected) << "L " << c.L;
    EXPECT_EQ(mismatched, 0) << "L " << c.L;
  }
}

TEST(DiffuseAreaLight, EmitsOnTheNormalSideUnlessTwoSided) {
  auto quad = ceiling();
  auto one = make_area_light(quad, 0, {});
  auto two = make_area_light(quad, 0, {bool_param("twosided", true)});
  Point3 p(0, 0, 1);
  Normal3 n(0, 0, -1);
  EXPECT_EQ(one->L(p, n, {}, {0, 0, -1}), RGB(1));
  EXPECT_EQ(one->L(p, n, {}, {0, 0, 1}), RGB(0));
  EXPECT_EQ(two->L(p, n, {}, {0, 0, 1}), RGB(1));
  EXPECT_FALSE(one->sample_li(at({0, 0, 2}), {0.5f, 0.5f}));  // behind the light
  auto ls = two->sample_li(at({0, 0, 2}), {0.5f, 0.5f});
  ASSERT_TRUE(ls);
  EXPECT_EQ(ls->L, RGB(1));
  EXPECT_NEAR(one->phi().r, 4 * kPi, 1e-5);
  EXPECT_NEAR(two->phi().r, 8 * kPi, 1e-5);
  EXPECT_EQ(one->pdf_li(at({0, 0, 0}), {0, 0, 1}, nullptr), 0);
}

// Alpha 0 cuts the emission out everywhere (and with it every light sample); alpha 0.25
// keeps it at a quarter of the surface's points: 2,500 of 10,000 on a grid, within 3 sigma.
TEST(DiffuseAreaLight, EmitsOnlyWhereAlphaKeepsTheSurface) {
  auto quad = ceiling();
  auto cut = make_area_light(quad, 0, {}, std::make_shared<ConstantTexture>(RGB(0)));
  EXPECT_EQ(cut->L({0, 0, 1}, {0, 0, -1}, {0.5f, 0.5f}, {0, 0, -1}), RGB(0));
  EXPECT_FALSE(cut->sample_li(at({0, 0, 0}), {0.5f, 0.5f}));
  auto quarter = make_area_light(quad, 0, {}, std::make_shared<ConstantTexture>(RGB(0.25f)));
  int lit = 0;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      Point3 p(-1 + 0.02f * float(i), -1 + 0.02f * float(j), 1);
      lit += quarter->L(p, {0, 0, -1}, {}, {0, 0, -1}) == RGB(1);
    }
  EXPECT_NEAR(lit, 2500, 3 * std::sqrt(10000 * 0.25 * 0.75));
}

TEST(DiffuseAreaLight, PowerIsSharedByAllPrimitivesOfTheShape) {
  auto quads = std::make_shared<TestQuads>(std::vector<TestQuads::Quad>{
      {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}, {{5, 0, 0}, {1, 0, 0}, {0, 1, 0}}});
  std::vector<Parameter> params = {number_param(ParamType::RGB, "L", {1, 1, 2}),
                                   number_param(ParamType::Float, "power", {50}),
                                   bool_param("twosided", true)};
  auto big = make_area_light(quads, 0, params);
  auto small = make_area_light(quads, 1, params);
  EXPECT_NEAR(big->phi().luminance() + small->phi().luminance(), 50, 1e-3);
  EXPECT_NEAR(big->phi().luminance() / small->phi().luminance(), 4, 1e-4);
}

}  // namespace
}  // namespace entropic
