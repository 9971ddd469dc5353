#include "film/white_balance.h"

#include <algorithm>

#include "core/color.h"
#include "core/transform.h"

namespace entropic {

namespace {

// The colour matrices are linear maps, composed and inverted as the 3x3 parts of Transforms.
Transform linear_map(const std::array<std::array<float, 3>, 3>& rows) {
  Matrix4 m = Matrix4::identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[size_t(i)][size_t(j)] = rows[size_t(i)][size_t(j)];
  return Transform(m);
}

// Bradford's cone response matrix (XYZ -> LMS), the one pbrt-v4's WhiteBalance uses.
const Transform& bradford() {
  static const Transform b = linear_map(
      {{{0.8951f, 0.2664f, -0.1614f}, {-0.7502f, 1.7135f, 0.0367f}, {0.0389f, -0.0685f, 1.0296f}}});
  return b;
}

// entropic's RGB -> XYZ: its RGB is linear sRGB divided by the RGB of the equal-energy white
// (core/color.h), so undo that first, then IEC 61966-2-1's linear sRGB -> XYZ (the inverse of
// xyz_to_linear_srgb); equal-energy XYZ (1, 1, 1) is then RGB (1, 1, 1).
Transform entropic_rgb_to_xyz() {
  RGB e = xyz_to_linear_srgb(1, 1, 1);
  return linear_map({{{0.4124564f, 0.3575761f, 0.1804375f},
                      {0.2126729f, 0.7151522f, 0.0721750f},
                      {0.0193339f, 0.1191920f, 0.9503041f}}}) *
         Transform::scale(e.r, e.g, e.b);
}

}  // namespace

Point2 daylight_chromaticity(double kelvin) {
  double t = kelvin, t2 = t * t, t3 = t2 * t;
  double x = t <= 7000 ? -4.6070e9 / t3 + 2.9678e6 / t2 + 0.09911e3 / t + 0.244063
                       : -2.0064e9 / t3 + 1.9018e6 / t2 + 0.24748e3 / t + 0.237040;
  return Point2(float(x), float(-3 * x * x + 2.870 * x - 0.275));
}

ColorMatrix white_balance(double kelvin) {
  Transform to_xyz = entropic_rgb_to_xyz();
  Vec3 source;  // the illuminant's XYZ at Y = 1
  double cct = kelvin * 1.4388 / 1.4380;
  if (cct >= 4000) {
    Point2 xy = daylight_chromaticity(std::min(cct, 25000.0));
    source = Vec3(xy.x / xy.y, 1, (1 - xy.x - xy.y) / xy.y);
  } else {
    RGB b = blackbody_rgb(float(cct));
    source = to_xyz.vector(Vec3(b.r, b.g, b.b));
    source = source / source.y;
  }
  Vec3 from = bradford().vector(source), to = bradford().vector(Vec3(1, 1, 1));
  Transform adapt =
      bradford().inverse() * Transform::scale(to.x / from.x, to.y / from.y, to.z / from.z) * bradford();
  Transform rgb = to_xyz.inverse() * adapt * to_xyz;
  ColorMatrix out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.m[size_t(3 * i + j)] = rgb.matrix().m[size_t(i)][size_t(j)];
  return out;
}

}  // namespace entropic
