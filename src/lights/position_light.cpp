#include "lights/position_light.h"

namespace entropic {

std::optional<LightLiSample> PositionLight::sample_li(const LightSampleContext& ctx,
                                                      Point2) const {
  Vec3 d = p_ - ctx.p;
  float d2 = length_squared(d);
  if (d2 == 0) return std::nullopt;
  Vec3 wi = d / std::sqrt(d2);
  RGB I = intensity(-wi);
  if (I.is_black()) return std::nullopt;
  return LightLiSample{I / d2, wi, 1, p_};
}

LightBounds PositionLight::point_bounds(float peak, const DirectionCone& cone,
                                        float cos_theta_e) const {
  Bounds3 box;
  box.expand(p_);
  return LightBounds{box, cone, cos_theta_e, std::max(0.0f, peak), false};
}

DirectionCone world_cone(const Transform& light_to_world, const Vec3& axis, float cos_theta) {
  // Angles survive when the images of the axes are orthogonal and of one length.
  Vec3 x = light_to_world.vector({1, 0, 0}), y = light_to_world.vector({0, 1, 0}),
       z = light_to_world.vector({0, 0, 1});
  float s = length_squared(x), tolerance = 1e-4f * s;
  bool keeps_angles = std::abs(length_squared(y) - s) <= tolerance &&
                      std::abs(length_squared(z) - s) <= tolerance &&
                      std::abs(dot(x, y)) <= tolerance && std::abs(dot(y, z)) <= tolerance &&
                      std::abs(dot(x, z)) <= tolerance;
  if (!keeps_angles || cos_theta <= -1) return DirectionCone::everywhere();
  // Slightly wider: the transformed axis carries rounding.
  return {normalize(light_to_world.vector(axis)), std::max(-1.0f, cos_theta - 1e-5f)};
}

}  // namespace entropic
