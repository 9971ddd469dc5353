#include "lights/light_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace entropic {

namespace {

bool inside(const Bounds3& b, const Point3& p) {
  return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y &&
         p.z >= b.min.z && p.z <= b.max.z;
}

// The cosine of the half-angle of the cone around unit `axis` (from p towards the box) that
// holds every direction from p to the box, or -1 for every direction. Where the corners lie
// within less than pi/2 of the axis, so does the whole box: the directions within an acute
// angle of an axis form a convex cone. (Written without early exits, so that the compiler
// computes the eight corners' square roots and quotients side by side: this runs twice per
// tree level for every light sample and every light pdf.)
float box_cone_cos(const Bounds3& b, const Point3& p, const Vec3& axis) {
  float cosines[8];
  bool degenerate = false;
  for (int i = 0; i < 8; ++i) {
    float dx = (i & 1 ? b.max.x : b.min.x) - p.x, dy = (i & 2 ? b.max.y : b.min.y) - p.y,
          dz = (i & 4 ? b.max.z : b.min.z) - p.z;
    float len2 = dx * dx + dy * dy + dz * dz;
    degenerate |= !(len2 > 0);
    cosines[i] = (dx * axis.x + dy * axis.y + dz * axis.z) / std::sqrt(len2);
  }
  float cos_theta = *std::min_element(cosines, cosines + 8);
  return !degenerate && cos_theta > 0 ? std::min(cos_theta, 1.0f) : -1;
}

}  // namespace

float LightBounds::importance(const Point3& p, const Normal3& n) const {
  Point3 pc = box.center();
  float dist2 = length_squared(p - pc);
  float radius2 = length_squared(box.diagonal()) / 4;  // of the box's bounding sphere
  // Near a group's centre the inverse square law would explode (and starve its siblings): no
  // nearer than half its bounding sphere's radius.
  float d2 = std::max(dist2, radius2 / 4);
  if (!(d2 > 0)) return 0;  // p is the point light itself, which does not light it

  constexpr float kMax = std::numeric_limits<float>::max();  // sums of importances stay finite
  if (inside(box, p) || !(dist2 > 0)) return std::min(phi / d2, kMax);
  Vec3 wi = (p - pc) / std::sqrt(dist2);  // from the lights towards p
  // Farther than its diameter from the box, the cone around the box's bounding sphere is
  // nearly as tight as the corners' and costs one square root instead of eight (most points
  // lit are far from most lights); nearer, the sphere would hold p and bound nothing.
  float cos_theta_b = dist2 > 4 * radius2 ? std::sqrt(1 - radius2 / dist2)
                                          : box_cone_cos(box, p, -wi);
  if (cos_theta_b <= -1) return std::min(phi / d2, kMax);

  float cos_theta_w = dot(normals.w, wi);
  if (two_sided) cos_theta_w = std::abs(cos_theta_w);
  // theta' = max(0, theta_w - theta_o - theta_b).
  float cos_theta_p = cos_reduced(cos_reduced(cos_theta_w, normals.cos_theta), cos_theta_b);
  if (cos_theta_p < cos_theta_e - 1e-5f) return 0;  // clearly outside, rounding aside
  float importance = phi * cos_theta_p / d2;

  if (n != Normal3(0, 0, 0)) {
    // Light may arrive from either side (transmission): the angle to the nearer pole.
    float cos_theta_i = std::abs(dot(wi, n)) / length(n);
    importance *= cos_reduced(cos_theta_i, cos_theta_b);
  }
  return std::min(importance, kMax);
}

LightBounds bounds_union(const LightBounds& a, const LightBounds& b) {
  if (a.phi == 0) return b;
  if (b.phi == 0) return a;
  LightBounds u;
  u.box = a.box;
  u.box.expand(b.box);
  u.normals = cone_union(a.normals, b.normals);
  u.cos_theta_e = std::min(a.cos_theta_e, b.cos_theta_e);
  u.phi = a.phi + b.phi;
  u.two_sided = a.two_sided || b.two_sided;
  return u;
}

}  // namespace entropic
