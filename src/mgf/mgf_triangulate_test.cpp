#include "mgf/mgf_triangulate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace entropic {
namespace {

using Polygon = std::vector<Point3>;  // in the z = 0 plane

// The shoelace area: the reference the triangles must add up to.
double shoelace(const Polygon& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Point3 &u = p[i], &v = p[(i + 1) % p.size()];
    a += double(u.x) * v.y - double(v.x) * u.y;
  }
  return a / 2;
}

double signed_area(const Point3& a, const Point3& b, const Point3& c) {
  return ((double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x)) / 2;
}

// Even-odd point in polygon (crossing count), independent of the triangulation.
bool inside(const Polygon& p, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].y > y) != (p[j].y > y) &&
        x < (p[j].x - p[i].x) * (y - p[i].y) / (double(p[j].y) - p[i].y) + p[i].x)
      in = !in;
  return in;
}

std::vector<int> iota_loop(size_t n, int first = 0) {
  std::vector<int> loop(n);
  std::iota(loop.begin(), loop.end(), first);
  return loop;
}

// Every triangle faces +z, their areas add up to `area`, and random points are covered once
// where `in` says they are inside and not at all elsewhere.
template <typename Inside>
void expect_exact_cover(const std::vector<Point3>& points, const std::vector<IndexTriangle>& tris,
                        double area, Inside in) {
  double sum = 0;
  Bounds3 box;
  for (const Point3& q : points) box.expand(q);
  for (const auto& t : tris) {
    double a = signed_area(points[t[0]], points[t[1]], points[t[2]]);
    EXPECT_GT(a, 0) << "a triangle is flipped or degenerate";
    sum += a;
  }
  EXPECT_NEAR(sum, area, 1e-9 * std::abs(area) + 1e-9);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(box.min.x, box.max.x), uy(box.min.y, box.max.y);
  int wrong = 0;
  for (int s = 0; s < 3000; ++s) {
    double x = ux(rng), y = uy(rng);
    int covered = 0;
    for (const auto& t : tris) {
      const Point3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
      Point3 q(float(x), float(y), 0);
      if (signed_area(a, b, q) > 0 && signed_area(b, c, q) > 0 && signed_area(c, a, q) > 0)
        ++covered;
    }
    wrong += covered != (in(x, y) ? 1 : 0);
  }
  // Points within rounding of an edge may count 0 (they lie on no triangle's interior).
  EXPECT_LE(wrong, 3);
}

void expect_simple_polygon_triangulated(const Polygon& p) {
  std::vector<int> loop = iota_loop(p.size());
  std::vector<IndexTriangle> tris = triangulate_polygon(p, loop);
  EXPECT_EQ(tris.size(), p.size() - 2);
  expect_exact_cover(p, tris, shoelace(p), [&](double x, double y) { return inside(p, x, y); });
}

// Teeth along the top of a bar: 2 teeth + 3 vertices.
Polygon sawtooth(int teeth) {
  Polygon p{Point3(0, 0, 0), Point3(float(teeth), 0, 0)};
  for (int k = teeth; k >= 1; --k) {
    p.push_back(Point3(float(k), 3, 0));
    p.push_back(Point3(float(k) - 0.5f, 1, 0));
  }
  p.push_back(Point3(0, 3, 0));
  return p;
}

// Long thin teeth hanging from a spine: 4 teeth vertices.
Polygon comb(int teeth) {
  Polygon p{Point3(0, 11, 0)};
  for (int i = 0; i < teeth; ++i) {
    p.push_back(Point3(float(2 * i), 0, 0));
    p.push_back(Point3(float(2 * i + 1), 0, 0));
    if (i + 1 < teeth) {
      p.push_back(Point3(float(2 * i + 1), 10, 0));
      p.push_back(Point3(float(2 * i + 2), 10, 0));
    }
  }
  p.push_back(Point3(float(2 * teeth - 1), 11, 0));
  return p;
}

// A band winding `turns` times around the origin: out along one edge, back along the other.
Polygon spiral(int samples, double turns) {
  Polygon outer, inner;
  for (int i = 0; i < samples; ++i) {
    double theta = 2 * kPi * turns * i / (samples - 1);
    double r = 1 + theta / (2 * kPi);
    outer.push_back(Point3(float((r + 0.25) * std::cos(theta)), float((r + 0.25) * std::sin(theta)), 0));
    inner.push_back(Point3(float((r - 0.25) * std::cos(theta)), float((r - 0.25) * std::sin(theta)), 0));
  }
  Polygon p(outer.begin(), outer.end());  // counter-clockwise: the band is on the left
  p.insert(p.end(), inner.rbegin(), inner.rend());
  return p;
}

// Star-shaped about the origin with random radii: most vertices are reflex or nearly so.
Polygon star(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(0.2, 1);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    double a = 2 * kPi * i / n, r = i % 2 ? radius(rng) : 1;
    p.push_back(Point3(float(r * std::cos(a)), float(r * std::sin(a)), 0));
  }
  return p;
}

Polygon regular(int n, double r = 1, double cx = 0, double cy = 0) {
  Polygon p;
  for (int i = 0; i < n; ++i)
    p.push_back(Point3(float(cx + r * std::cos(2 * kPi * i / n)), float(cy + r * std::sin(2 * kPi * i / n)), 0));
  return p;
}

TEST(Triangulate, SawtoothCombSpiralStarAndConvexGiveNMinus2Triangles) {
  for (int teeth : {1, 5, 100, 498}) expect_simple_polygon_triangulated(sawtooth(teeth));
  for (int teeth : {2, 25, 250}) expect_simple_polygon_triangulated(comb(teeth));
  for (int samples : {20, 200, 500}) expect_simple_polygon_triangulated(spiral(samples, 3));
  for (int n : {6, 100, 1000}) expect_simple_polygon_triangulated(star(n, unsigned(n)));
  for (int n : {4, 400, 1000}) expect_simple_polygon_triangulated(regular(n));
  // The counts: a 100-tooth sawtooth has 203 vertices.
  EXPECT_EQ(triangulate_polygon(sawtooth(100), iota_loop(203)).size(), 201u);
}

TEST(Triangulate, ClockwiseAndTiltedPolygonsKeepTheirWinding) {
  Polygon p = comb(10);
  std::reverse(p.begin(), p.end());  // clockwise about +z: the triangles face -z
  std::vector<IndexTriangle> tris = triangulate_polygon(p, iota_loop(p.size()));
  ASSERT_EQ(tris.size(), p.size() - 2);
  double sum = 0;
  for (const auto& t : tris) {
    EXPECT_LT(signed_area(p[t[0]], p[t[1]], p[t[2]]), 0);
    sum += signed_area(p[t[0]], p[t[1]], p[t[2]]);
  }
  EXPECT_NEAR(sum, shoelace(p), 1e-9);
  // In the x = y plane the projection drops an axis; the 3-D areas still add up.
  Polygon q = sawtooth(20), tilted;
  for (const Point3& v : q) tilted.push_back(Point3(v.x, v.x, v.y));
  double area = 0;
  for (const auto& t : triangulate_polygon(tilted, iota_loop(q.size())))
    area += length(cross(tilted[t[1]] - tilted[t[0]], tilted[t[2]] - tilted[t[0]])) / 2;
  EXPECT_NEAR(area, shoelace(q) * std::sqrt(2.0), 1e-4);
}

TEST(Triangulate, CollinearVerticesStillGiveNMinus2Triangles) {
  // A 4 x 2 rectangle with every integer point of its boundary as a vertex (12 vertices),
  // as MGF rooms with T-junctions have: no vertex dropped, none left degenerate.
  Polygon p;
  for (int x = 0; x < 4; ++x) p.push_back(Point3(float(x), 0, 0));
  for (int y = 0; y < 2; ++y) p.push_back(Point3(4, float(y), 0));
  for (int x = 4; x > 0; --x) p.push_back(Point3(float(x), 2, 0));
  for (int y = 2; y > 0; --y) p.push_back(Point3(0, float(y), 0));
  expect_simple_polygon_triangulated(p);
}

TEST(Triangulate, HolesAreBridgedAndCoveredExactly) {
  // A 10 x 10 square (counter-clockwise) with a 3 x 3 grid of unit squares and a 200-vertex
  // star as holes, wound either way.
  std::vector<Point3> points{Point3(0, 0, 0), Point3(10, 0, 0), Point3(10, 10, 0), Point3(0, 10, 0)};
  std::vector<int> outer = iota_loop(4);
  std::vector<std::vector<int>> holes;
  std::vector<Polygon> hole_polygons;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      float x = 1.5f + 2.5f * float(i), y = 1 + 2 * float(j);
      Polygon h{Point3(x, y, 0), Point3(x, y + 1, 0), Point3(x + 1, y + 1, 0), Point3(x + 1, y, 0)};
      if ((i + j) % 2) std::reverse(h.begin(), h.end());
      holes.push_back(iota_loop(4, int(points.size())));
      points.insert(points.end(), h.begin(), h.end());
      hole_polygons.push_back(h);
    }
  Polygon s = star(200, 3);
  for (Point3& v : s) v = Point3(v.x * 0.4f + 5.2f, v.y * 0.4f + 8.8f, 0);
  holes.push_back(iota_loop(s.size(), int(points.size())));
  points.insert(points.end(), s.begin(), s.end());
  hole_polygons.push_back(s);

  std::vector<IndexTriangle> tris = triangulate_with_holes(points, outer, holes);
  EXPECT_EQ(tris.size(), points.size() + 2 * holes.size() - 2);
  double area = 100;
  for (const Polygon& h : hole_polygons) area -= std::abs(shoelace(h));
  expect_exact_cover(points, tris, area, [&](double x, double y) {
    for (const Polygon& h : hole_polygons)
      if (inside(h, x, y)) return false;
    return true;
  });
}

TEST(Triangulate, ConcaveOuterContourWithAHoleInItsNotch) {
  // A U shape whose hole sits in one arm: the nearest outer vertex is across the notch and
  // not visible, so the bridge must go elsewhere.
  std::vector<Point3> points{Point3(0, 0, 0), Point3(6, 0, 0), Point3(6, 6, 0), Point3(4, 6, 0),
                             Point3(4, 1, 0), Point3(2, 1, 0), Point3(2, 6, 0), Point3(0, 6, 0),
                             Point3(0.5f, 4, 0), Point3(1.5f, 4, 0), Point3(1.5f, 5, 0),
                             Point3(0.5f, 5, 0)};
  std::vector<std::vector<int>> holes{{8, 9, 10, 11}};
  std::vector<IndexTriangle> tris = triangulate_with_holes(points, iota_loop(8), holes);
  EXPECT_EQ(tris.size(), 12u);
  Polygon u(points.begin(), points.begin() + 8), h(points.begin() + 8, points.end());
  expect_exact_cover(points, tris, 36 - 10 - 1,
                     [&](double x, double y) { return inside(u, x, y) && !inside(h, x, y); });
}

}  // namespace
}  // namespace entropic
