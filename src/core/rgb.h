// Linear sRGB radiometric triples. entropic renders in RGB, not spectrally: spectrum and
// blackbody parameters are converted to linear sRGB when the scene is loaded (core/color.h).
#pragma once

#include <algorithm>
#include <cmath>

namespace entropic {

struct RGB {
  float r = 0, g = 0, b = 0;
  constexpr RGB() = default;
  constexpr explicit RGB(float v) : r(v), g(v), b(v) {}
  constexpr RGB(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
  float& operator[](int i) { return i == 0 ? r : (i == 1 ? g : b); }
  RGB operator+(const RGB& o) const { return {r + o.r, g + o.g, b + o.b}; }
  RGB operator-(const RGB& o) const { return {r - o.r, g - o.g, b - o.b}; }
  RGB operator*(const RGB& o) const { return {r * o.r, g * o.g, b * o.b}; }
  RGB operator/(const RGB& o) const { return {r / o.r, g / o.g, b / o.b}; }
  RGB operator*(float s) const { return {r * s, g * s, b * s}; }
  RGB operator/(float s) const { float i = 1 / s; return {r * i, g * i, b * i}; }
  RGB& operator+=(const RGB& o) { r += o.r; g += o.g; b += o.b; return *this; }
  RGB& operator*=(const RGB& o) { r *= o.r; g *= o.g; b *= o.b; return *this; }
  RGB& operator*=(float s) { r *= s; g *= s; b *= s; return *this; }
  bool operator==(const RGB&) const = default;
  bool is_black() const { return r == 0 && g == 0 && b == 0; }
  float max_component() const { return std::max({r, g, b}); }
  float average() const { return (r + g + b) / 3; }
  // Relative luminance of linear sRGB (the middle row of the RGB->XYZ matrix, thesis eq. 2.53).
  float luminance() const { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }
  bool is_finite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
};

inline RGB operator*(float s, const RGB& c) { return c * s; }
inline RGB exp(const RGB& c) { return {std::exp(c.r), std::exp(c.g), std::exp(c.b)}; }
inline RGB sqrt(const RGB& c) { return {std::sqrt(c.r), std::sqrt(c.g), std::sqrt(c.b)}; }
inline RGB clamp_zero(const RGB& c) {
  return {std::max(0.0f, c.r), std::max(0.0f, c.g), std::max(0.0f, c.b)};
}
inline RGB clamp(const RGB& c, float lo, float hi) {
  return {std::clamp(c.r, lo, hi), std::clamp(c.g, lo, hi), std::clamp(c.b, lo, hi)};
}

}  // namespace entropic
