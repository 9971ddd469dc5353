#include "core/sphere_mapping.h"

namespace entropic {

std::optional<EnvironmentMapping> environment_mapping(int width, int height) {
  if (width <= 0 || height <= 0) return std::nullopt;
  if (width == height) return EnvironmentMapping::EqualArea;
  if (width == 2 * height) return EnvironmentMapping::Equirectangular;
  return std::nullopt;
}

// The square [-1,1]^2 folds onto an octahedron: the inner diamond |u| + |v| <= 1 is the upper
// hemisphere, the four outer triangles the lower one. The distance r from the diamond's rim
// (r = 1 on the equator) sets z = +-(1 - r^2), which makes the map area-preserving, and the
// position along the diamond's edge sets phi linearly within each quadrant.
Vec3 equal_area_square_to_sphere(Point2 p) {
  float u = 2 * p.x - 1, v = 2 * p.y - 1;
  float au = std::abs(u), av = std::abs(v);
  float signed_distance = 1 - (au + av);
  float r = 1 - std::abs(signed_distance);
  float phi = (r == 0 ? 1 : (av - au) / r + 1) * (kPi / 4);
  float z = std::copysign(1 - r * r, signed_distance);
  float s = r * safe_sqrt(2 - r * r);
  return {std::copysign(std::cos(phi), u) * s, std::copysign(std::sin(phi), v) * s, z};
}

Point2 equal_area_sphere_to_square(const Vec3& w) {
  float ax = std::abs(w.x), ay = std::abs(w.y), az = std::abs(w.z);
  float r = safe_sqrt(1 - az);
  float a = std::max(ax, ay), b = std::min(ax, ay);
  float t = a == 0 ? 0 : b / a;
  float phi = std::atan(t) * (2 / kPi);  // in [0, 1] over a quadrant's half
  if (ax < ay) phi = 1 - phi;
  float v = phi * r;
  float u = r - v;
  if (w.z < 0) {  // unfold into the outer triangle of this quadrant
    std::swap(u, v);
    u = 1 - u;
    v = 1 - v;
  }
  u = std::copysign(u, w.x);
  v = std::copysign(v, w.y);
  return {std::clamp((u + 1) / 2, 0.0f, 1.0f), std::clamp((v + 1) / 2, 0.0f, 1.0f)};
}

Vec3 equirect_square_to_sphere(Point2 p) {
  float theta = p.y * kPi, phi = p.x * 2 * kPi;
  return spherical_direction(std::sin(theta), std::cos(theta), phi);
}

Point2 equirect_sphere_to_square(const Vec3& w) {
  return {std::min(spherical_phi(w) * kInv2Pi, kOneMinusEpsilon),
          std::min(spherical_theta(w) * kInvPi, 1.0f)};
}

Vec3 square_to_sphere(EnvironmentMapping m, Point2 p) {
  return m == EnvironmentMapping::EqualArea ? equal_area_square_to_sphere(p)
                                            : equirect_square_to_sphere(p);
}

Point2 sphere_to_square(EnvironmentMapping m, const Vec3& w) {
  return m == EnvironmentMapping::EqualArea ? equal_area_sphere_to_square(w)
                                            : equirect_sphere_to_square(w);
}

float sphere_jacobian(EnvironmentMapping m, Point2 p) {
  if (m == EnvironmentMapping::EqualArea) return 4 * kPi;
  return 2 * kPi * kPi * std::sin(p.y * kPi);
}

}  // namespace entropic
