#include "core/direction_cone.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/rng.h"

namespace entropic {
namespace {

Vec3 random_direction(PCG32& rng) {
  float z = 1 - 2 * rng.uniform(), phi = 2 * kPi * rng.uniform();
  float r = safe_sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// A direction of `c` at angle theta from its axis, turned by phi around it.
Vec3 direction_in(const DirectionCone& c, float theta, float phi) {
  return Frame::from_z(c.w).from_local(spherical_direction(std::sin(theta), std::cos(theta), phi));
}

// The union holds both cones' edges, and is no wider than the wider cone or half the angle
// between the far edges.
TEST(DirectionCone, UnionHoldsBothCones) {
  PCG32 rng(2, 5);
  for (int i = 0; i < 2000; ++i) {
    DirectionCone a{random_direction(rng), std::cos(rng.uniform() * kPi / 2)};
    DirectionCone b{random_direction(rng), std::cos(rng.uniform() * kPi / 2)};
    DirectionCone u = cone_union(a, b);
    for (const DirectionCone& c : {a, b})
      for (int k = 0; k < 16; ++k) {
        Vec3 w = direction_in(c, safe_acos(c.cos_theta), 2 * kPi * k / 16);
        EXPECT_GE(dot(w, u.w), u.cos_theta - 1e-5f) << i;
      }
    float span = safe_acos(a.cos_theta) + safe_acos(dot(a.w, b.w)) + safe_acos(b.cos_theta);
    if (!u.is_everywhere()) {
      float widest = std::max({safe_acos(a.cos_theta), safe_acos(b.cos_theta), span / 2});
      EXPECT_LE(safe_acos(u.cos_theta), widest + 1e-3f);
    }
  }
}

TEST(DirectionCone, NestedAndOppositeCones) {
  DirectionCone wide{{0, 0, 1}, 0}, narrow{normalize(Vec3(0.3f, 0, 1)), 0.99f};
  DirectionCone u = cone_union(wide, narrow);
  EXPECT_EQ(u.w, wide.w);
  EXPECT_EQ(u.cos_theta, wide.cos_theta);
  EXPECT_TRUE(cone_union(DirectionCone{{0, 0, 1}, 1}, DirectionCone{{0, 0, -1}, 1}).is_everywhere());
  EXPECT_TRUE(cone_union(wide, DirectionCone::everywhere()).is_everywhere());
  // Two normals at right angles: the cone halfway between them, 45 degrees wide.
  DirectionCone x = cone_union(DirectionCone{{1, 0, 0}, 1}, DirectionCone{{0, 1, 0}, 1});
  EXPECT_NEAR(x.w.x, std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(x.w.y, std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(x.cos_theta, std::sqrt(0.5f), 1e-4f);
}

TEST(DirectionCone, CosReduced) {
  EXPECT_FLOAT_EQ(cos_reduced(std::cos(0.3f), std::cos(0.5f)), 1);  // clamped at 0
  EXPECT_NEAR(cos_reduced(std::cos(1.2f), std::cos(0.5f)), std::cos(0.7f), 1e-6f);
}

}  // namespace
}  // namespace entropic
