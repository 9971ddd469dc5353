// What a light BVH knows of a light or a group of lights (pbrt-v4's LightBounds, after Conty
// Estevez and Kulla 2018, "Importance sampling of many lights with adaptive tree
// splitting"): where it is, around which directions it emits, and how strongly.
#pragma once

#include "core/direction_cone.h"
#include "core/math.h"

namespace entropic {

struct LightBounds {
  Bounds3 box;            // every emitting point (world space)
  DirectionCone normals;  // every direction emission is centred on (theta_o)
  // Emission reaches this far beyond `normals` (theta_e): pi/2 for a diffuse surface, a spot
  // light's falloff width, 0 for a sharp cone.
  float cos_theta_e = 0;
  // The peak radiant intensity (W/sr; an area light's L * area, its intensity along its
  // normal), the largest RGB channel: importance() estimates an irradiance from it.
  float phi = 0;
  bool two_sided = false;  // emits around -normals too

  // An estimate of the irradiance this light (group) gives at point `p` with normal `n` (zero:
  // no normal, a point in a medium): phi cos(theta') / d^2, d the distance to the box's
  // centre, theta' the smallest angle between the emission cone and the direction to p, times
  // the cosine at p, both angles reduced by the half-angle of the cone of directions from p
  // to the box. Zero only where no point of the box can emit towards p.
  float importance(const Point3& p, const Normal3& n) const;
};

// Bounds of two lights (groups) together.
LightBounds bounds_union(const LightBounds& a, const LightBounds& b);

}  // namespace entropic
