#include "scene/polygon_crossings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace entropic {
namespace {

// Layers z = 0, 1, 2, 3 of a 4 x 4 grid of unit cells over [0, 4]^2: quads, except that
// odd layers split each cell into two triangles along its diagonal from (x, y) to (x+1, y+1).
std::vector<PolygonCrossings::Polygon> layers() {
  std::vector<PolygonCrossings::Polygon> polygons;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        float fx = float(x), fy = float(y), fz = float(z);
        Point3 a(fx, fy, fz), b(fx + 1, fy, fz), c(fx + 1, fy + 1, fz), d(fx, fy + 1, fz);
        if (z % 2 == 0) {
          polygons.push_back({{a, b, c, d}, 4});
        } else {
          polygons.push_back({{a, b, c, c}, 3});  // below the diagonal (y - fy < x - fx)
          polygons.push_back({{a, c, d, d}, 3});
        }
      }
  return polygons;
}

// The polygon of layers() a point of layer z lies in, by hand.
int polygon_at(float px, float py, int z) {
  int x = int(std::floor(px)), y = int(std::floor(py));
  // Layers 0, 1, 2, 3 start at 0, 16, 48, 64 (16 quads, 32 triangles, 16, 32).
  int layer_start = z == 0 ? 0 : z == 1 ? 16 : z == 2 ? 48 : 64;
  if (z % 2 == 0) return layer_start + 4 * y + x;
  bool lower = py - float(y) < px - float(x);
  return layer_start + 2 * (4 * y + x) + (lower ? 0 : 1);
}

// Random steep rays through the layers find each layer once, in the polygon a plane
// intersection by hand gives, at its t; [tnear, tfar] cuts the list.
TEST(PolygonCrossings, FindsEveryLayerInTheRightPolygon) {
  std::vector<PolygonCrossings::Polygon> polygons = layers();
  PolygonCrossings scene(polygons);
  PCG32 rng(7, 11);
  std::vector<PolygonHit> hits;
  int checked = 0;
  for (int k = 0; k < 500; ++k) {
    Point3 o(0.2f + 3.6f * rng.uniform(), 0.2f + 3.6f * rng.uniform(), -1);
    Vec3 d = normalize(Vec3(0.2f * (rng.uniform() - 0.5f), 0.2f * (rng.uniform() - 0.5f), 1));
    // Layer z at t = (z - o.z) / d.z; skip rays passing within 1e-3 of an edge or diagonal.
    std::vector<PolygonHit> expected;
    bool near_edge = false;
    for (int z = 0; z < 4; ++z) {
      float t = (float(z) - o.z) / d.z;
      float px = o.x + t * d.x, py = o.y + t * d.y;
      float fx = px - std::floor(px), fy = py - std::floor(py);
      near_edge = near_edge || px < 0 || py < 0 || px > 4 || py > 4 || fx < 1e-3f ||
                  fx > 1 - 1e-3f || fy < 1e-3f || fy > 1 - 1e-3f ||
                  (z % 2 == 1 && std::abs(fx - fy) < 1e-3f);
      expected.push_back({t, polygon_at(px, py, z), {}});
    }
    if (near_edge) continue;
    ++checked;
    hits.clear();
    scene.intersect_every({o, d, 0, kInfinity}, &hits);
    std::sort(hits.begin(), hits.end(),
              [](const PolygonHit& a, const PolygonHit& b) { return a.t < b.t; });
    ASSERT_EQ(hits.size(), 4u);
    for (int z = 0; z < 4; ++z) {
      EXPECT_EQ(hits[z].polygon, expected[z].polygon) << "ray " << k << " layer " << z;
      EXPECT_NEAR(hits[z].t, expected[z].t, 1e-5f * expected[z].t);
    }
    hits.clear();
    scene.intersect_every({o, d, 0.5f * (expected[0].t + expected[1].t),
                           0.5f * (expected[2].t + expected[3].t)}, &hits);
    ASSERT_EQ(hits.size(), 2u);  // layers 1 and 2 only
    EXPECT_EQ(std::min(hits[0].polygon, hits[1].polygon), expected[1].polygon);
    EXPECT_EQ(std::max(hits[0].polygon, hits[1].polygon), expected[2].polygon);
  }
  EXPECT_GT(checked, 300);
}

// Both sides count, and a ray along a quad's diagonal reports that quad (once or twice: it
// lies on both of Embree's triangles), never another one of its layer.
TEST(PolygonCrossings, BothSidesAndDiagonals) {
  PolygonCrossings scene(layers());
  std::vector<PolygonHit> hits;
  scene.intersect_every({{2.25f, 1.6f, 5}, {0, 0, -1}, 0, kInfinity}, &hits);  // from above
  EXPECT_EQ(hits.size(), 4u);
  hits.clear();
  // Through (1.5, 1.5, 0): on the diagonal from (1, 2) to (2, 1) of quad 5 of layer 0.
  scene.intersect_every({{1.5f, 1.5f, -1}, {0, 0, 1}, 0, 0.5f + 1}, &hits);
  ASSERT_GE(hits.size(), 1u);
  ASSERT_LE(hits.size(), 2u);
  for (const PolygonHit& h : hits) {
    EXPECT_EQ(h.polygon, 5);
    EXPECT_NEAR(h.t, 1, 1e-6);
  }
  hits.clear();
  PolygonCrossings empty({});
  empty.intersect_every({{0, 0, -1}, {0, 0, 1}, 0, kInfinity}, &hits);
  EXPECT_TRUE(hits.empty());
}

// The normal is the plane's, facing where the corners wind counter-clockwise: +z for the
// layers, -x for a triangle in x = 5 wound the other way round, from either side.
TEST(PolygonCrossings, NormalFacesTheCounterClockwiseSide) {
  std::vector<PolygonCrossings::Polygon> polygons = layers();
  polygons.push_back({{Point3(5, 0, 0), Point3(5, 0, 1), Point3(5, 1, 0), Point3(5, 1, 0)}, 3});
  PolygonCrossings scene(polygons);
  std::vector<PolygonHit> hits;
  for (float dz : {1.0f, -1.0f}) {
    hits.clear();
    scene.intersect_every({{2.25f, 1.6f, dz > 0 ? -1.0f : 5.0f}, {0, 0, dz}, 0, kInfinity}, &hits);
    ASSERT_EQ(hits.size(), 4u);
    for (const PolygonHit& h : hits) {
      Vec3 n = normalize(h.normal);
      EXPECT_NEAR(n.z, 1, 1e-6);
      EXPECT_NEAR(std::abs(n.x) + std::abs(n.y), 0, 1e-6);
    }
  }
  for (float dx : {1.0f, -1.0f}) {
    hits.clear();
    scene.intersect_every({{dx > 0 ? 4.0f : 6.0f, 0.2f, 0.3f}, {dx, 0, 0}, 0, kInfinity}, &hits);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_EQ(hits[0].polygon, int(polygons.size()) - 1);
    EXPECT_NEAR(normalize(hits[0].normal).x, -1, 1e-6);
  }
}

}  // namespace
}  // namespace entropic
