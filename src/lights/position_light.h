// The base of the lights at a single point (pbrt-v4's point, spot, goniometric and projection
// lights): each gives its radiant intensity per direction, and the incident radiance at a
// point is that intensity over the squared distance.
#pragma once

#include "lights/light.h"

namespace entropic {

class PositionLight : public Light {
 public:
  explicit PositionLight(const Point3& p) : p_(p) {}

  LightType type() const final { return LightType::DeltaPosition; }
  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, Point2 u) const final;
  float pdf_li(const LightSampleContext&, const Vec3&, const SurfaceInteraction*) const final {
    return 0;
  }

 protected:
  // Radiant intensity towards unit world direction `w`.
  virtual RGB intensity(const Vec3& w) const = 0;
  // The bounds of this point emitting at most `peak` (W/sr) within `cone` (world space) and
  // cos_theta_e beyond it.
  LightBounds point_bounds(float peak, const DirectionCone& cone = DirectionCone::everywhere(),
                           float cos_theta_e = 1) const;

  Point3 p_;  // world space
};

// The world-space cone of directions whose light-space angle to unit `axis` is at most
// acos(cos_theta), when light_to_world keeps angles (a rotation times a uniform scale, maybe
// mirrored); every direction otherwise, where a cone would not bound them.
DirectionCone world_cone(const Transform& light_to_world, const Vec3& axis, float cos_theta);

}  // namespace entropic
