#include "lights/light_bounds.h"

#include <algorithm>
#include <limits>

namespace entropic {

float LightBounds::importance(const Point3& p, const Normal3& n) const {
  Point3 pc = box.center();
  float r2 = length_squared(box.diagonal()) / 4;  // the bounding sphere's squared radius
  float dist2 = length_squared(p - pc);
  // Close to the box the inverse square law would explode: no nearer than the sphere's radius.
  float d2 = std::max(dist2, r2);
  if (!(d2 > 0)) return 0;  // p is the point light itself, which does not light it

  // Inside the bounding sphere every direction may come from the box.
  if (dist2 <= r2) return std::min(phi / d2, std::numeric_limits<float>::max());
  float cos_theta_b = safe_sqrt(1 - r2 / dist2);
  Vec3 wi = (p - pc) / std::sqrt(dist2);  // from the lights towards p

  float cos_theta_w = dot(normals.w, wi);
  if (two_sided) cos_theta_w = std::abs(cos_theta_w);
  // theta' = max(0, theta_w - theta_o - theta_b).
  float cos_theta_p = cos_reduced(cos_reduced(cos_theta_w, normals.cos_theta), cos_theta_b);
  if (cos_theta_p < cos_theta_e) return 0;
  float importance = phi * cos_theta_p / d2;

  if (n != Normal3(0, 0, 0)) {
    // Light may arrive from either side (transmission): the angle to the nearer pole.
    float cos_theta_i = std::abs(dot(wi, n)) / length(n);
    importance *= cos_reduced(cos_theta_i, cos_theta_b);
  }
  return std::min(importance, std::numeric_limits<float>::max());  // sums stay finite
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
