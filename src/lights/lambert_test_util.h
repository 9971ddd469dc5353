// Lambert's formula for the irradiance from a polygon of uniform radiance L (test support): at
// a point x with unit normal n, E = L * (1/2) |sum over the edges of theta_j (n . u_j)|, where
// theta_j is the angle the edge (p_j, p_j+1) subtends at x and u_j the unit normal of the plane
// through x and that edge. The polygon must lie wholly above the tangent plane at x.
#pragma once

#include <cmath>
#include <span>

#include "core/math.h"
#include "shapes/vec3d.h"

namespace entropic::test {

// E / L: the polygon's solid angle projected on the tangent plane at x (pi times the form
// factor), in double precision.
inline double projected_solid_angle(const Point3& x, const Vec3& n,
                                    std::span<const Point3> polygon) {
  double sum = 0;
  for (size_t j = 0; j < polygon.size(); ++j) {
    Vec3d a(polygon[j] - x), b(polygon[(j + 1) % polygon.size()] - x);
    Vec3d c = cross(a, b);
    double sine = length(c);
    if (sine == 0) continue;
    sum += std::atan2(sine, dot(a, b)) * dot(c, Vec3d(n)) / sine;
  }
  return std::abs(sum) / 2;
}

}  // namespace entropic::test
