// Scenes with known answers for the complexity tests: the closed unit cube's analytic form
// factors and a polyhedral sphere seen from inside.
#pragma once

#include <cmath>
#include <vector>

#include "radiosity/test_scenes.h"

namespace entropic::test {

// Unit squares sharing an edge at a right angle (Howell's catalogue, C-14 with W = H = 1):
// (1/pi) (pi/2 - sqrt2 atan(1/sqrt2) + ln(3/4) / 4) = 0.20004.
inline const double kCubeAdjacent =
    (kPi / 2 - std::sqrt(2.0) * std::atan(1 / std::sqrt(2.0)) + std::log(0.75) / 4) / M_PI;
// Parallel unit squares one apart (C-11 with X = Y = 1):
// (2/pi) (ln(4/3) / 2 + 2 sqrt2 atan(1/sqrt2) - pi/2) = 0.19982.
inline const double kCubeOpposite =
    2 / M_PI * (std::log(4.0 / 3) / 2 + 2 * std::sqrt(2.0) * std::atan(1 / std::sqrt(2.0)) - M_PI / 2);

// A sphere of radius r about the origin as a latitude-longitude polyhedron (`rings` bands,
// 2 rings cells a band; triangles at the poles), every cell facing the centre.
inline std::vector<Patch> inner_sphere(float r, int rings) {
  auto at = [&](int ring, int sector) {
    double theta = M_PI * ring / rings, phi = M_PI * sector / rings;
    return Point3(float(r * std::sin(theta) * std::cos(phi)),
                  float(r * std::sin(theta) * std::sin(phi)), float(r * std::cos(theta)));
  };
  std::vector<Patch> patches;
  for (int ring = 0; ring < rings; ++ring)
    for (int s = 0; s < 2 * rings; ++s) {
      Point3 a = at(ring, s), b = at(ring, s + 1), c = at(ring + 1, s + 1), d = at(ring + 1, s);
      Patch p = ring == 0 ? triangle(a, c, d)
                : ring == rings - 1 ? triangle(a, b, c)
                                    : quad(a, b, c, d);
      if (dot(p.normal, Point3(0, 0, 0) - p.corners[0]) < 0) {
        std::swap(p.corners[1], p.corners[p.corner_count - 1]);
        p.normal = -p.normal;
      }
      patches.push_back(p);
    }
  return patches;
}

}  // namespace entropic::test
