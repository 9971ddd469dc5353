// Parameterisations of the unit sphere by the unit square, for environment images and the
// spherical camera. In both, image row 0 (the top of the file) is v = 0 and +z is "up".
#pragma once

#include <optional>

#include "core/math.h"

namespace entropic {

enum class EnvironmentMapping {
  // Clarberg's equal-area octahedral map ("Fast Equal-Area Mapping of the (Hemi)Sphere using
  // SIMD", 2008), pbrt-v4's format for square images: the centre is +z, the corners -z, the
  // middle of the right edge +x and of the bottom edge +y. Every pixel covers the same solid
  // angle, 4 pi / pixel count.
  EqualArea,
  // Latitude-longitude (pbrt-v3's convention for 2:1 images): u = phi / 2 pi with phi measured
  // from +x towards +y, v = theta / pi from +z (top row) to -z (bottom row).
  Equirectangular,
};

// Square images are equal-area, 2:1 images equirectangular; anything else has no mapping.
std::optional<EnvironmentMapping> environment_mapping(int width, int height);

Vec3 equal_area_square_to_sphere(Point2 p);
Point2 equal_area_sphere_to_square(const Vec3& w);  // w unit
Vec3 equirect_square_to_sphere(Point2 p);
Point2 equirect_sphere_to_square(const Vec3& w);  // w unit

Vec3 square_to_sphere(EnvironmentMapping m, Point2 p);
Point2 sphere_to_square(EnvironmentMapping m, const Vec3& w);
// Solid angle per unit square area at p (the Jacobian determinant of square_to_sphere):
// 4 pi for the equal-area map, 2 pi^2 sin(theta) for the equirectangular one.
float sphere_jacobian(EnvironmentMapping m, Point2 p);

}  // namespace entropic
