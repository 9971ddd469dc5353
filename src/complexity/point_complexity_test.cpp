// The point fields at points where they are known: the centres of a cube and of a sphere.
#include "complexity/point_complexity.h"

#include <gtest/gtest.h>

#include <cmath>

#include "complexity/scene_complexity.h"
#include "complexity/test_scenes.h"

namespace entropic {
namespace {

struct Fields {
  PointComplexity pc;
  CellShares shares;
};

Fields fields_at(const std::vector<Patch>& patches, const Point3& x, uint64_t rays) {
  PatchScene scene(patches);
  ElementTree cells = uniform_cells(scene.patches(), 0);
  GlobalLineCounts counts = cast_global_lines(scene, cells, {200'000, 1});
  Fields f;
  f.shares = channel_shares(cells, counts);
  f.pc = point_complexity(scene, cells, f.shares, x, rays, 5);
  return f;
}

// E[log2 cos theta] over uniform directions from the centre of the unit cube, by the
// midpoint rule on one face (z = 1/2 from the centre): d omega = (1/2) / r^3 du dv.
double cube_centre_mean_log2_cos() {
  const int n = 1000;
  double sum = 0, solid_angle = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double u = (i + 0.5) / n - 0.5, v = (j + 0.5) / n - 0.5;
      double r = std::sqrt(u * u + v * v + 0.25), w = 0.5 / (r * r * r) / (double(n) * n);
      sum += w * std::log2(0.5 / r);
      solid_angle += w;
    }
  EXPECT_NEAR(solid_angle, 4 * M_PI / 6, 1e-5);  // a sixth of the sphere
  return sum / solid_angle;
}

TEST(PointComplexity, CentreOfTheCube) {
  const uint64_t rays = 200'000;
  Fields f = fields_at(test::closed_box(RGB(0.5f), -1, RGB(0)), {0.5f, 0.5f, 0.5f}, rays);
  EXPECT_EQ(f.pc.lost, 0u);
  // Every face subtends a sixth of the sphere, and a_i = 1/6: H_p = log2 6, I_p = 0 (up to
  // its bias 5 / (2 N ln 2) and noise), and H_c = -log2(1/6) exactly (Prop. 1: equal areas).
  EXPECT_NEAR(f.pc.entropy, std::log2(6.0), 1e-3);
  EXPECT_NEAR(f.pc.information, 0, 1e-3);
  EXPECT_NEAR(f.pc.cross_entropy, std::log2(6.0), 1e-12);
  EXPECT_NEAR(f.pc.cross_entropy, f.pc.entropy + f.pc.information, 1e-12);  // eq. 3.16
  // A face at distance 1/2 is met at r = 1 / (2 cos), log2(1 / r^2) = 2 + 2 log2 cos; with
  // A_T = 6: orientation = E[log2 cos], distance = log2(6 / (4 pi)) + 2 + 2 E[log2 cos].
  // log2 cos has a standard deviation below 0.5 over directions: 5 sigma for N rays.
  double mean = cube_centre_mean_log2_cos(), tolerance = 5 * 0.5 / std::sqrt(double(rays));
  EXPECT_NEAR(f.pc.orientation, mean, tolerance);
  EXPECT_NEAR(f.pc.distance, std::log2(6 / (4 * M_PI)) + 2 + 2 * mean, 2 * tolerance);
  EXPECT_NEAR(f.pc.continuous, f.pc.distance + f.pc.orientation, 1e-12);
  EXPECT_NEAR(f.pc.continuous, std::log2(6 / M_PI) + 3 * mean, 3 * tolerance);  // 0.103
}

// From the centre of a sphere every direction meets the surface head-on at distance R, and
// A_T = 4 pi R^2: I^c_p = 0 in both components; F_{x->i} = a_i, so I_p = 0 and H_c = H_p.
// On the inscribed polyhedron a ray meets a face at r in [d_min, R] (d_min the nearest face
// plane) with cos theta = d / r >= d_min / R, which bounds both components.
TEST(PointComplexity, CentreOfASphere) {
  const float R = 2;
  std::vector<Patch> sphere = test::inner_sphere(R, 32);
  double area = 0, d_min = R;
  for (const Patch& p : sphere) {
    area += p.area;
    d_min = std::min(d_min, double(std::abs(dot(p.normal, p.corners[0]))));
  }
  Fields f = fields_at(sphere, {0, 0, 0}, 200'000);
  // Rays through cracks at shared edges, or onto tiny pole triangles no global line reached.
  EXPECT_LE(f.pc.lost, 20u);
  EXPECT_GE(f.pc.distance, std::log2(area / (4 * M_PI * R * R)));
  EXPECT_LE(f.pc.distance, std::log2(area / (4 * M_PI * d_min * d_min)));
  EXPECT_GE(f.pc.orientation, std::log2(d_min / R));
  EXPECT_LE(f.pc.orientation, 0);
  EXPECT_LT(std::abs(f.pc.continuous), 0.02);  // -0.016 measured
  // I_p's bias for 2048 cells and 2e5 rays is 2047 / (2 N ln 2) = 0.0074 bits.
  EXPECT_LT(f.pc.information, 0.0074 + 0.005);
  EXPECT_NEAR(f.pc.cross_entropy, f.pc.entropy + f.pc.information, 1e-9);
}

TEST(PointComplexity, PointOutsideLosesItsDirections) {
  Fields f = fields_at(test::closed_box(RGB(0.5f), -1, RGB(0)), {5, 5, 5}, 1000);
  EXPECT_EQ(f.pc.lost, 1000u);  // misses, or outer sides that are not in the channel
  EXPECT_EQ(f.pc.entropy, 0);
}

}  // namespace
}  // namespace entropic
