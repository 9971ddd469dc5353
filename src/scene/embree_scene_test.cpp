#include "scene/embree_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/param_dict.h"

namespace entropic {
namespace {

std::shared_ptr<Geometry> shape(const std::string& name, std::vector<Parameter> params,
                                const Transform& t = {}, bool reverse_orientation = false) {
  ShapeContext ctx;
  ctx.object_to_world = t;
  ctx.reverse_orientation = reverse_orientation;
  auto g = shape_registry().create(name, ParamDict(std::move(params)), ctx, {});
  return g.at(0);
}

Parameter numbers(ParamType type, const std::string& name, std::vector<double> v) {
  return Parameter{type, name, std::move(v), {}, {}, {}};
}

// A unit right triangle in the plane z = 0 and a sphere of radius 1 at (0, 0, 5).
std::shared_ptr<Geometry> triangle(const Transform& t = {}) {
  return shape("trianglemesh", {numbers(ParamType::Point3, "P", {0, 0, 0, 1, 0, 0, 0, 1, 0})}, t);
}
std::shared_ptr<Geometry> sphere(const Transform& t = Transform::translate({0, 0, 5}),
                                 bool reverse_orientation = false) {
  return shape("sphere", {}, t, reverse_orientation);
}

// Distinct pointers for identity checks; never dereferenced.
int kMaterialTag, kLightTag;
const Material* kMaterial = reinterpret_cast<const Material*>(&kMaterialTag);
const Light* kLight = reinterpret_cast<const Light*>(&kLightTag);

void expect_vec_near(const Vec3& a, const Vec3& b, float eps = 1e-4f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

// The packet query finds what intersect() finds, from each ray's tnear on.
TEST(EmbreeScene, PacketQueriesAgreeWithSingleRays) {
  std::vector<Primitive> world = {{triangle(), kMaterial, {}}, {sphere(), nullptr, {kLight}}};
  EmbreeScene scene(std::move(world), {}, {});
  std::vector<PacketRay> rays = {
      {{0.25f, 0.25f, -2}, {0, 0, 1}, 0, kInfinity},  // the triangle at t = 2
      {{0.25f, 0.25f, -2}, {0, 0, 1}, 2.5f, kInfinity},  // beyond it: the sphere
      {{0.25f, 0.25f, -2}, {0, 0, 1}, 0, 1.5f},  // short of everything
      {{5, 5, 5}, {1, 0, 0}, 0, kInfinity},  // away from everything
  };
  std::vector<PacketHit> hits(rays.size());
  scene.intersect_packet(rays, hits);
  EXPECT_EQ(hits[0].geometry, 0);
  EXPECT_EQ(hits[0].primitive, 0);
  EXPECT_NEAR(hits[0].t, 2, 1e-6);
  EXPECT_EQ(hits[1].geometry, 1);
  auto single = scene.intersect(Ray{{0.25f, 0.25f, 0.5f}, {0, 0, 1}});
  ASSERT_TRUE(single);
  EXPECT_NEAR(hits[1].t, single->t + 2.5f, 1e-4);
  EXPECT_EQ(hits[2].geometry, -1);
  EXPECT_EQ(hits[3].geometry, -1);
}

TEST(EmbreeScene, HitsTrianglesAndAnalyticShapes) {
  std::vector<Primitive> world = {{triangle(), kMaterial, {}}, {sphere(), nullptr, {kLight}}};
  EmbreeScene scene(std::move(world), {}, {});
  auto a = scene.intersect(Ray{{0.25f, 0.25f, -2}, {0, 0, 2}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, 1, 1e-6);
  expect_vec_near(a->p, {0.25f, 0.25f, 0});
  expect_vec_near(a->n, {0, 0, 1});
  expect_vec_near(a->wo, {0, 0, -1});
  EXPECT_EQ(a->material, kMaterial);
  EXPECT_EQ(a->area_light, nullptr);

  auto b = scene.intersect(Ray{{0.25f, 0.25f, 1}, {0, 0, 1}});  // above the triangle
  ASSERT_TRUE(b);
  double z = 5 - std::sqrt(1 - 2 * 0.0625);
  EXPECT_NEAR(b->t, z - 1, 1e-5);
  expect_vec_near(b->n, normalize(Vec3(0.25f, 0.25f, float(z - 5))));
  EXPECT_EQ(b->material, nullptr);
  EXPECT_EQ(b->area_light, kLight);

  EXPECT_FALSE(scene.intersect(Ray{{2, 2, -1}, {0, 0, 1}}));
  EXPECT_FALSE(scene.intersect(Ray{{0.25f, 0.25f, 1}, {0, 0, 1}, 3.0f}));  // tmax short of it
  EXPECT_TRUE(scene.occluded(Ray{{0, 0, 10}, {0, 0, -1}, 5}));
  EXPECT_FALSE(scene.occluded(Ray{{0, 0, 10}, {0, 0, -1}, 3.9f}));  // stops short of z = 6
  EXPECT_TRUE(scene.occluded(Ray{{0.25f, 0.25f, 2}, {0, 0, -1}, 2.5f}));  // the triangle
  EXPECT_FALSE(scene.occluded(Ray{{0.25f, 0.25f, 2}, {0, 0, -1}, 1.9f}));
  Bounds3 bounds = scene.bounds();
  expect_vec_near(bounds.min, {-1, -1, 0});
  expect_vec_near(bounds.max, {1, 1, 6});
}

TEST(EmbreeScene, InstancesHitAtTheirPlacement) {
  std::map<std::string, std::vector<Primitive>> objects;
  objects["thing"] = {{sphere(), kMaterial, {}}, {triangle(), nullptr, {kLight}}};
  // Rotating 90 degrees about y maps (x, y, z) to (z, y, -x): the sphere's centre (0, 0, 5)
  // lands at (10, 0, 0), doubled to (20, 0, 0) with radius 2; the triangle's plane z = 0
  // becomes x = 10 (y in [0, 2], z in [-2, 0]) with its winding normal +z turned to +x.
  Transform place = Transform::translate({10, 0, 0}) * Transform::rotate(90, {0, 1, 0}) *
                    Transform::scale(2, 2, 2);
  std::vector<InstancePlacement> placements = {{"thing", place},
                                               {"thing", Transform::translate({0, 20, 0})}};
  EmbreeScene scene({}, std::move(objects), placements);

  // The sphere, hit from -x with an unnormalised direction.
  auto a = scene.intersect(Ray{{0, 0.5f, 0.5f}, {4, 0, 0}});
  ASSERT_TRUE(a);
  double x = 20 - std::sqrt(4 - 0.5);
  EXPECT_NEAR(a->t, x / 4, 1e-5);
  expect_vec_near(a->p, {float(x), 0.5f, 0.5f});
  expect_vec_near(a->n, normalize(Vec3(float(x - 20), 0.5f, 0.5f)));
  expect_vec_near(a->wo, {-1, 0, 0});
  EXPECT_EQ(a->material, kMaterial);
  EXPECT_EQ(a->area_light, nullptr);

  // The triangle, at object-space point (0.15, 0.75, 0).
  auto c = scene.intersect(Ray{{0, 1.5f, -0.3f}, {1, 0, 0}});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->t, 10, 1e-4);
  expect_vec_near(c->p, {10, 1.5f, -0.3f});
  expect_vec_near(c->n, {1, 0, 0});
  EXPECT_EQ(c->area_light, kLight);
  EXPECT_EQ(c->material, nullptr);

  // The second placement, only translated: the sphere at (0, 20, 5).
  auto d = scene.intersect(Ray{{0, 20, 10}, {0, 0, -1}});
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->t, 4, 1e-5);
  expect_vec_near(d->n, {0, 0, 1});
  EXPECT_TRUE(scene.occluded(Ray{{0.2f, 20.2f, -5}, {0, 0, 1}, 5.5f}));   // its triangle
  EXPECT_FALSE(scene.occluded(Ray{{0.2f, 20.2f, -5}, {0, 0, 1}, 4.5f}));

  Bounds3 bounds = scene.bounds();
  EXPECT_NEAR(bounds.max.x, 22, 1e-4);
  EXPECT_NEAR(bounds.max.y, 21, 1e-4);
  EXPECT_NEAR(bounds.min.z, -2, 1e-4);
}

// The triangle faces +z (its winding). One-sided, it is hit from above only; from below, the
// ray goes on to a two-sided copy at z = 1.
TEST(EmbreeScene, OneSidedTrianglesAreInvisibleFromBehind) {
  std::vector<Primitive> world = {{triangle(), kMaterial, {}, true}};
  world.push_back({shape("trianglemesh",
                         {numbers(ParamType::Point3, "P", {0, 0, 1, 1, 0, 1, 0, 1, 1})}),
                   nullptr, {}});
  EmbreeScene scene(std::move(world), {}, {});
  auto front = scene.intersect(Ray{{0.25f, 0.25f, 0.5f}, {0, 0, -1}});
  ASSERT_TRUE(front);
  EXPECT_NEAR(front->t, 0.5f, 1e-6);
  EXPECT_EQ(front->material, kMaterial);
  auto behind = scene.intersect(Ray{{0.25f, 0.25f, -1}, {0, 0, 1}});
  ASSERT_TRUE(behind);
  EXPECT_NEAR(behind->t, 2, 1e-6);
  EXPECT_EQ(behind->material, nullptr);
  EXPECT_TRUE(scene.occluded(Ray{{0.25f, 0.25f, 0.5f}, {0, 0, -1}, 1}));
  EXPECT_FALSE(scene.occluded(Ray{{0.25f, 0.25f, -1}, {0, 0, 1}, 1.5f}));
}

// Turned 180 degrees about x, the instanced triangle lies at y in [-1, 0] facing -z: the cull
// compares the normal and the ray in the same (instance) space.
TEST(EmbreeScene, OneSidedInstancesCullInTheirOwnSpace) {
  std::map<std::string, std::vector<Primitive>> objects;
  objects["panel"] = {{triangle(), kMaterial, {}, true}};
  EmbreeScene scene({}, std::move(objects), {{"panel", Transform::rotate(180, {1, 0, 0})}});
  auto front = scene.intersect(Ray{{0.25f, -0.25f, -1}, {0, 0, 1}});
  ASSERT_TRUE(front);
  EXPECT_NEAR(front->t, 1, 1e-5);
  expect_vec_near(front->n, {0, 0, -1});
  EXPECT_FALSE(scene.intersect(Ray{{0.25f, -0.25f, 1}, {0, 0, -1}}));
  EXPECT_TRUE(scene.occluded(Ray{{0.25f, -0.25f, -1}, {0, 0, 1}, 2}));
  EXPECT_FALSE(scene.occluded(Ray{{0.25f, -0.25f, 1}, {0, 0, -1}, 2}));
}

// A one-sided unit sphere at the origin is seen from outside only; turned inside out
// (ReverseOrientation) it shows its far side to a ray from outside, t = 4 from z = -3.
TEST(EmbreeScene, OneSidedQuadricsShowTheirFrontRoot) {
  EmbreeScene outward({{sphere(Transform()), nullptr, {}, true}}, {}, {});
  auto a = outward.intersect(Ray{{0, 0, -3}, {0, 0, 1}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->t, 2, 1e-5);
  EXPECT_FALSE(outward.intersect(Ray{{0, 0, 0}, {0, 0, 1}}));
  EXPECT_FALSE(outward.occluded(Ray{{0, 0, 0}, {0, 0, 1}, 5}));

  EmbreeScene inward({{sphere(Transform(), true), nullptr, {}, true}}, {}, {});
  auto b = inward.intersect(Ray{{0, 0, -3}, {0, 0, 1}});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->t, 4, 1e-5);
  expect_vec_near(b->n, {0, 0, -1});
  EXPECT_FALSE(inward.occluded(Ray{{0, 0, -3}, {0, 0, 1}, 3}));
  EXPECT_TRUE(inward.occluded(Ray{{0, 0, -3}, {0, 0, 1}, 5}));
}

// Alpha 0 hides a surface from every ray; alpha 0.3 lets a ray through where a hash of the
// ray is at least 0.3: 70% of 10,000 parallel rays, within 3 sigma (1.4%), and the same rays
// again for the same ray. Shadow rays agree with closest hits.
TEST(EmbreeScene, AlphaCutsSurfacesOutPerRay) {
  auto constant = [](float a) { return std::make_shared<ConstantTexture>(RGB(a)); };
  EmbreeScene hidden({{triangle(), nullptr, {}, false, constant(0)},
                      {sphere(Transform()), nullptr, {}, false, constant(0)}},
                     {}, {});
  EXPECT_FALSE(hidden.intersect(Ray{{0.25f, 0.25f, -2}, {0, 0, 1}}));
  EXPECT_FALSE(hidden.occluded(Ray{{0.25f, 0.25f, -2}, {0, 0, 1}, 10}));

  EmbreeScene scene({{triangle(), kMaterial, {}, false, constant(0.3f)}}, {}, {});
  int through = 0, agree = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    Ray ray{{0.1f + 0.5f * float(i % 100) / 100, 0.1f + 0.3f * float(i / 100) / 100, -1},
            {0, 0, 1}, 2};
    bool hit = scene.intersect(ray).has_value();
    through += !hit;
    agree += hit == scene.occluded(ray) && hit == scene.intersect(ray).has_value();
  }
  EXPECT_NEAR(double(through) / n, 0.7, 3 * std::sqrt(0.21 / n));
  EXPECT_EQ(agree, n);
}

// Surfaces without a BSDF ("interface") are hit by rays but let shadow rays through, for
// triangles (a filter) and analytic shapes (their own occlusion test) alike, in the world and
// in instances; a blocker behind them still blocks. The triangle at z = 0, the sphere's front
// at z = 4, a blocking triangle at z = 8.
TEST(EmbreeScene, SurfacesWithoutBsdfLetShadowRaysThrough) {
  auto primitives = [] {
    return std::vector<Primitive>{{triangle(), kMaterial, {}, false, nullptr, false},
                                  {sphere(), kMaterial, {}, false, nullptr, false},
                                  {triangle(Transform::translate({0, 0, 8})), kMaterial, {}}};
  };
  auto check = [](const EmbreeScene& scene, const Vec3& offset, const char* where) {
    Point3 o = Point3(0.25f, 0.25f, -2) + offset;
    auto first = scene.intersect(Ray{o, {0, 0, 1}});
    ASSERT_TRUE(first) << where;
    EXPECT_NEAR(first->t, 2, 1e-5) << where;
    auto sphere_hit = scene.intersect(Ray{o + Vec3(0, 0, 3), {0, 0, 1}});
    ASSERT_TRUE(sphere_hit) << where;
    EXPECT_NEAR(sphere_hit->t, 5 - std::sqrt(1 - 2 * 0.0625) - 1, 1e-5) << where;
    EXPECT_FALSE(scene.occluded(Ray{o, {0, 0, 1}, 9.5f})) << where;  // to just before z = 8
    EXPECT_TRUE(scene.occluded(Ray{o, {0, 0, 1}, 10.5f})) << where;  // past the blocker
  };
  check(EmbreeScene(primitives(), {}, {}), {}, "world");
  std::map<std::string, std::vector<Primitive>> objects;
  objects["glass"] = primitives();
  check(EmbreeScene({}, std::move(objects), {{"glass", Transform::translate({0, 30, 0})}}),
        {0, 30, 0}, "instance");
}

TEST(EmbreeScene, UnknownObjectIsAnError) {
  EXPECT_THROW(EmbreeScene({}, {}, {{"missing", Transform()}}), std::runtime_error);
}

TEST(EmbreeScene, ConcurrentQueriesAgree) {
  EmbreeScene scene({{sphere(), nullptr, {}}, {triangle(), nullptr, {}}}, {}, {});
  auto work = [&](int* hits) {
    for (int i = 0; i < 20000; ++i) {
      float x = (i % 200) / 100.0f - 1, y = (i / 200) / 50.0f - 1;
      if (scene.intersect(Ray{{x, y, -1}, {0, 0, 1}})) ++*hits;
    }
  };
  int h1 = 0, h2 = 0;
  std::thread t1(work, &h1), t2(work, &h2);
  t1.join();
  t2.join();
  EXPECT_EQ(h1, h2);
  EXPECT_GT(h1, 0);
}

}  // namespace
}  // namespace entropic
