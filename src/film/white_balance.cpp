#include "film/white_balance.h"

#include "core/color.h"

namespace entropic {

namespace {

// A 3x3 matrix in double for composing the balance; entropic has no linear-algebra
// dependency, and nine numbers do not justify one.
struct M3 {
  double a[3][3];
  M3 operator*(const M3& o) const {
    M3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r.a[i][j] += a[i][k] * o.a[k][j];
    return r;
  }
  std::array<double, 3> operator*(const std::array<double, 3>& v) const {
    std::array<double, 3> r{};
    for (int i = 0; i < 3; ++i) r[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
    return r;
  }
  M3 inverse() const {  // by cofactors
    const auto& m = a;
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    M3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
        r.a[i][j] = (m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]) / det;
      }
    return r;
  }
  static M3 diagonal(const std::array<double, 3>& d) {
    return {{{d[0], 0, 0}, {0, d[1], 0}, {0, 0, d[2]}}};
  }
};

// Bradford's cone response matrix (XYZ -> LMS), the one pbrt-v4's WhiteBalance uses.
constexpr M3 kBradford{{{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};
// IEC 61966-2-1 linear sRGB -> XYZ (D65), the inverse of xyz_to_linear_srgb.
constexpr M3 kSrgbToXyz{{{0.4124564, 0.3575761, 0.1804375},
                        {0.2126729, 0.7151522, 0.0721750},
                        {0.0193339, 0.1191920, 0.9503041}}};

// entropic's RGB -> XYZ: its RGB is linear sRGB divided by the RGB of the equal-energy white
// (core/color.h), so undo that first; equal-energy XYZ (1, 1, 1) is then RGB (1, 1, 1).
M3 entropic_rgb_to_xyz() {
  RGB e = xyz_to_linear_srgb(1, 1, 1);
  return kSrgbToXyz * M3::diagonal({e.r, e.g, e.b});
}

}  // namespace

Point2 daylight_chromaticity(double kelvin) {
  double t = kelvin, t2 = t * t, t3 = t2 * t;
  double x = t <= 7000 ? -4.6070e9 / t3 + 2.9678e6 / t2 + 0.09911e3 / t + 0.244063
                       : -2.0064e9 / t3 + 1.9018e6 / t2 + 0.24748e3 / t + 0.237040;
  return Point2(float(x), float(-3 * x * x + 2.870 * x - 0.275));
}

ColorMatrix white_balance(double kelvin) {
  M3 to_xyz = entropic_rgb_to_xyz();
  std::array<double, 3> source;
  double cct = kelvin * 1.4388 / 1.4380;
  if (cct >= 4000) {
    Point2 xy = daylight_chromaticity(std::min(cct, 25000.0));
    source = {xy.x / xy.y, 1, (1 - xy.x - xy.y) / xy.y};
  } else {
    RGB b = blackbody_rgb(float(cct));
    source = to_xyz * std::array<double, 3>{b.r, b.g, b.b};
    double y = source[1];
    for (double& v : source) v /= y;
  }
  std::array<double, 3> from = kBradford * source, to = kBradford * std::array<double, 3>{1, 1, 1};
  M3 adapt = kBradford.inverse() * M3::diagonal({to[0] / from[0], to[1] / from[1], to[2] / from[2]}) * kBradford;
  M3 rgb = to_xyz.inverse() * adapt * to_xyz;
  ColorMatrix out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.m[size_t(3 * i + j)] = float(rgb.a[i][j]);
  return out;
}

}  // namespace entropic
