// Small fixed-size vector maths used everywhere: vectors, points, bounds and helpers.
// Written here rather than taken from a library because every hot loop of the renderer
// uses these types and they must stay trivially copyable, header-only and inlinable.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace entropic {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 0.31830988618379067154f;
inline constexpr float kInv2Pi = 0.15915494309189533577f;
inline constexpr float kInv4Pi = 0.07957747154594766788f;
inline constexpr float kInfinity = std::numeric_limits<float>::infinity();
// Largest float strictly below 1, so that a sample in [0,1) never rounds up to 1.
inline constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

template <typename T> constexpr T sqr(T v) { return v * v; }
inline float lerp(float t, float a, float b) { return (1 - t) * a + t * b; }
inline float radians(float deg) { return deg * (kPi / 180.0f); }
inline float degrees(float rad) { return rad * (180.0f / kPi); }
inline float safe_sqrt(float v) { return std::sqrt(std::max(0.0f, v)); }
inline float safe_acos(float v) { return std::acos(std::clamp(v, -1.0f, 1.0f)); }

struct Vec2 {
  float x = 0, y = 0;
  constexpr Vec2() = default;
  constexpr Vec2(float x_, float y_) : x(x_), y(y_) {}
  float operator[](int i) const { return i == 0 ? x : y; }
  float& operator[](int i) { return i == 0 ? x : y; }
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(float s) const { return {x * s, y * s}; }
  Vec2 operator/(float s) const { return {x / s, y / s}; }
  bool operator==(const Vec2&) const = default;
};
using Point2 = Vec2;

struct Point2i {
  int x = 0, y = 0;
  bool operator==(const Point2i&) const = default;
};

struct Vec3 {
  float x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  constexpr Vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
  float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator-() const { return {-x, -y, -z}; }
  Vec3 operator*(float s) const { return {x * s, y * s, z * s}; }
  Vec3 operator/(float s) const { float r = 1 / s; return {x * r, y * r, z * r}; }
  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  Vec3& operator*=(float s) { x *= s; y *= s; z *= s; return *this; }
  bool operator==(const Vec3&) const = default;
};
// Points and normals share the vector type; names at the call sites carry the meaning.
using Point3 = Vec3;
using Normal3 = Vec3;

inline Vec3 operator*(float s, const Vec3& v) { return v * s; }
inline float dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float abs_dot(const Vec3& a, const Vec3& b) { return std::abs(dot(a, b)); }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length_squared(const Vec3& v) { return dot(v, v); }
inline float length(const Vec3& v) { return std::sqrt(dot(v, v)); }
inline Vec3 normalize(const Vec3& v) { return v / length(v); }
inline float distance(const Point3& a, const Point3& b) { return length(a - b); }
inline float distance_squared(const Point3& a, const Point3& b) { return length_squared(a - b); }
inline Vec3 min(const Vec3& a, const Vec3& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
inline Vec3 max(const Vec3& a, const Vec3& b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
inline Vec3 abs(const Vec3& v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }
inline float max_component(const Vec3& v) { return std::max({v.x, v.y, v.z}); }
// Flips n to lie in the hemisphere of v.
inline Vec3 face_forward(const Vec3& n, const Vec3& v) { return dot(n, v) < 0 ? -n : n; }
inline Vec3 reflect(const Vec3& wo, const Vec3& n) { return -wo + n * (2 * dot(wo, n)); }

// Builds an orthonormal basis around a unit vector (Duff et al. 2017, branchless).
inline void coordinate_system(const Vec3& v1, Vec3* v2, Vec3* v3) {
  float sign = std::copysign(1.0f, v1.z);
  float a = -1 / (sign + v1.z);
  float b = v1.x * v1.y * a;
  *v2 = Vec3(1 + sign * sqr(v1.x) * a, sign * b, -sign * v1.x);
  *v3 = Vec3(b, sign + sqr(v1.y) * a, -v1.y);
}

// An orthonormal frame; to_local/from_local convert between world and shading space,
// where the frame's z axis is the normal.
struct Frame {
  Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  static Frame from_z(const Vec3& z) {
    Frame f;
    f.z = z;
    coordinate_system(z, &f.x, &f.y);
    return f;
  }
  // A frame whose z is n and whose x follows the tangent t as closely as possible.
  static Frame from_xz(const Vec3& t, const Vec3& n) {
    Vec3 x = t - n * dot(n, t);
    float len = length(x);
    if (!(len > 1e-8f)) return from_z(n);
    Frame f;
    f.z = n;
    f.x = x / len;
    f.y = cross(n, f.x);
    return f;
  }
  Vec3 to_local(const Vec3& v) const { return {dot(v, x), dot(v, y), dot(v, z)}; }
  Vec3 from_local(const Vec3& v) const { return x * v.x + y * v.y + z * v.z; }
};

struct Bounds2i {
  Point2i min{0, 0}, max{0, 0};  // half-open: [min, max)
  int width() const { return max.x - min.x; }
  int height() const { return max.y - min.y; }
  long long area() const { return (long long)width() * height(); }
  bool empty() const { return max.x <= min.x || max.y <= min.y; }
  bool operator==(const Bounds2i&) const = default;
};

struct Bounds2 {
  Point2 min{0, 0}, max{1, 1};
  bool operator==(const Bounds2&) const = default;
};

struct Bounds3 {
  Point3 min{kInfinity, kInfinity, kInfinity};
  Point3 max{-kInfinity, -kInfinity, -kInfinity};
  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void expand(const Point3& p) { min = entropic::min(min, p); max = entropic::max(max, p); }
  void expand(const Bounds3& b) { min = entropic::min(min, b.min); max = entropic::max(max, b.max); }
  Vec3 diagonal() const { return max - min; }
  Point3 center() const { return (min + max) * 0.5f; }
  // Bounding sphere, used by distant and infinite lights.
  void bounding_sphere(Point3* c, float* r) const {
    *c = center();
    *r = empty() ? 0.0f : distance(*c, max);
  }
};

// Spherical coordinates of a unit vector (z up).
inline float spherical_theta(const Vec3& v) { return safe_acos(v.z); }
inline float spherical_phi(const Vec3& v) {
  float p = std::atan2(v.y, v.x);
  return p < 0 ? p + 2 * kPi : p;
}
inline Vec3 spherical_direction(float sin_theta, float cos_theta, float phi) {
  return {std::clamp(sin_theta, -1.0f, 1.0f) * std::cos(phi),
          std::clamp(sin_theta, -1.0f, 1.0f) * std::sin(phi), std::clamp(cos_theta, -1.0f, 1.0f)};
}

// Shading-space trigonometry: the normal is +z.
inline float cos_theta(const Vec3& w) { return w.z; }
inline float abs_cos_theta(const Vec3& w) { return std::abs(w.z); }
inline float cos2_theta(const Vec3& w) { return w.z * w.z; }
inline float sin2_theta(const Vec3& w) { return std::max(0.0f, 1 - cos2_theta(w)); }
inline float sin_theta(const Vec3& w) { return std::sqrt(sin2_theta(w)); }
inline float tan2_theta(const Vec3& w) { return sin2_theta(w) / cos2_theta(w); }
inline float cos_phi(const Vec3& w) {
  float s = sin_theta(w);
  return s == 0 ? 1 : std::clamp(w.x / s, -1.0f, 1.0f);
}
inline float sin_phi(const Vec3& w) {
  float s = sin_theta(w);
  return s == 0 ? 0 : std::clamp(w.y / s, -1.0f, 1.0f);
}
inline bool same_hemisphere(const Vec3& a, const Vec3& b) { return a.z * b.z > 0; }

}  // namespace entropic
