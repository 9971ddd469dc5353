// A cone of unit directions (an axis and a half-angle, stored as its cosine): the bound on
// the normals or emission directions of a set of lights that a light BVH keeps per node.
#pragma once

#include "core/math.h"

namespace entropic {

struct DirectionCone {
  Vec3 w{0, 0, 1};
  float cos_theta = 1;  // -1: every direction

  static DirectionCone everywhere() { return {{0, 0, 1}, -1}; }
  bool is_everywhere() const { return cos_theta <= -1; }
};

// The smallest cone around both cones (the bounding cone of two cones: its half-angle
// covers the angle between the axes and both half-angles).
DirectionCone cone_union(const DirectionCone& a, const DirectionCone& b);

// cos(max(0, theta_a - theta_b)) from the cosines of two angles in [0, pi]: the cosine of an
// angle reduced by another, clamped at zero.
inline float cos_reduced(float cos_a, float cos_b) {
  if (cos_a >= cos_b) return 1;  // theta_a <= theta_b
  return cos_a * cos_b + safe_sqrt(1 - sqr(cos_a)) * safe_sqrt(1 - sqr(cos_b));
}

}  // namespace entropic
