// Patch scenes built by hand for the radiosity tests.
#pragma once

#include <vector>

#include "radiosity/patches.h"

namespace entropic::test {

// A quad patch with corners a, b, c, d (counter-clockwise seen from the front).
inline Patch quad(Point3 a, Point3 b, Point3 c, Point3 d, RGB rho = RGB(0.5f), RGB e = RGB(0)) {
  Patch p;
  p.corners = {a, b, c, d};
  p.corner_count = 4;
  p.normal = normalize(cross(b - a, c - a));
  p.area = length(cross(b - a, c - a)) * 0.5f + length(cross(c - a, d - a)) * 0.5f;
  p.reflectance = rho;
  p.emission = e;
  return p;
}

inline Patch triangle(Point3 a, Point3 b, Point3 c, RGB rho = RGB(0.5f)) {
  Patch p;
  p.corners = {a, b, c, c};
  p.corner_count = 3;
  p.normal = normalize(cross(b - a, c - a));
  p.area = 0.5f * length(cross(b - a, c - a));
  p.reflectance = rho;
  return p;
}

// The inside of the unit cube [0,1]^3 as six inward-facing quads: 0 floor (z = 0), 1 ceiling,
// 2 x = 0, 3 x = 1, 4 y = 0, 5 y = 1; all of reflectance rho, patch `emitter` emitting E
// (none if it is -1).
inline std::vector<Patch> closed_box(RGB rho, int emitter, RGB E) {
  std::vector<Patch> p = {
      quad({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, rho),  // floor
      quad({0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, rho),  // ceiling
      quad({0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}, rho),  // x = 0
      quad({1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}, rho),  // x = 1
      quad({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, rho),  // y = 0
      quad({0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}, rho),  // y = 1
  };
  // Each faces the inside.
  for (Patch& q : p)
    if (dot(q.normal, Point3(0.5f, 0.5f, 0.5f) - q.corners[0]) < 0) {
      std::swap(q.corners[1], q.corners[3]);
      q.normal = -q.normal;
    }
  if (emitter >= 0) p[emitter].emission = E;
  return p;
}

// The closed box with every wall emitting E: B = E / (1 - rho) everywhere in the limit.
inline std::vector<Patch> furnace_box(RGB rho, RGB E) {
  std::vector<Patch> p = closed_box(rho, -1, RGB(0));
  for (Patch& q : p) q.emission = E;
  return p;
}

}  // namespace entropic::test
