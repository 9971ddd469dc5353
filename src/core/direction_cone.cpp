#include "core/direction_cone.h"

#include <utility>

namespace entropic {

DirectionCone cone_union(const DirectionCone& a_in, const DirectionCone& b_in) {
  if (a_in.is_everywhere() || b_in.is_everywhere()) return DirectionCone::everywhere();
  // a is the wider cone.
  bool swap = b_in.cos_theta < a_in.cos_theta;
  const DirectionCone& a = swap ? b_in : a_in;
  const DirectionCone& b = swap ? a_in : b_in;
  float theta_a = safe_acos(a.cos_theta), theta_b = safe_acos(b.cos_theta);
  float theta_d = safe_acos(dot(a.w, b.w));  // between the axes
  if (std::min(theta_d + theta_b, kPi) <= theta_a) return a;  // b lies inside a

  // The union's half-angle spans from a's far edge to b's; its axis turns from a.w towards
  // b.w by what the half-angle grew beyond a's.
  float theta = (theta_a + theta_d + theta_b) / 2;
  if (theta >= kPi) return DirectionCone::everywhere();
  Vec3 towards = b.w - a.w * dot(a.w, b.w);  // b.w's part orthogonal to a.w
  float len = length(towards);
  if (!(len > 1e-7f)) return DirectionCone::everywhere();  // opposite axes
  float turn = theta - theta_a;
  Vec3 w = a.w * std::cos(turn) + towards * (std::sin(turn) / len);
  // Widened by float rounding's worth so that both cones stay inside.
  return {normalize(w), std::cos(std::min(theta * (1 + 1e-5f) + 1e-6f, kPi))};
}

}  // namespace entropic
