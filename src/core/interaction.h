// Rays and the description of a ray-surface hit that shading, lights and integrators share.
#pragma once

#include <cstdint>

#include "core/math.h"

namespace entropic {

class Material;
class Light;
class Medium;

// The media on the two sides of a surface (pbrt-v4's MediumInterface): `inside` against the
// geometric normal, `outside` along it. Null is vacuum.
struct MediumInterface {
  const Medium* inside = nullptr;
  const Medium* outside = nullptr;
  // Only a surface whose sides differ changes the medium of a ray that crosses it; any other
  // (including one that names the same medium twice) leaves the ray in the medium it was in.
  bool is_transition() const { return inside != outside; }
};

struct Ray {
  Point3 o;
  Vec3 d;
  float tmax = kInfinity;
  // Where in the shutter interval the ray travels, in [0, 1] from the transforms' start time
  // to their end time (TransformTimes): what animated geometry is interpolated by.
  float time = 0;
  Point3 at(float t) const { return o + d * t; }
};

struct SurfaceInteraction {
  Point3 p;
  float t = 0;           // ray parameter of the hit
  Normal3 n;             // geometric normal, unit, on the shape's outside (ReverseOrientation flips it)
  Normal3 ns;            // shading normal, unit, in the hemisphere of n
  // pbrt-v4's shading geometry: the partial derivatives of the shading point and normal in
  // (u, v). dpdu orients anisotropic BSDFs; bump and normal maps perturb all four.
  Vec3 dpdu, dpdv;
  Normal3 dndu, dndv;
  Point2 uv;
  Vec3 wo;               // unit direction back towards the ray origin
  float time = 0;        // the ray's time, which rays leaving the surface keep
  const Material* material = nullptr;   // null only for surfaces with no material at all
  const Light* area_light = nullptr;    // the emitter of this primitive, if it has one
  const MediumInterface* media = nullptr;  // the primitive's media if they differ; null otherwise
  // Which primitive was hit: the index of its geometry among the scene's world primitives
  // and of the primitive in that geometry (for integrators that keep data per primitive,
  // such as radiosity's patches). Inside an instance, the instance's own indices.
  uint32_t geometry_index = 0, primitive_index = 0;

  // A ray leaving the surface towards `w`, offset along the geometric normal so that it does
  // not hit the surface it starts on. The offset scales with the magnitude of the position.
  Ray spawn_ray(const Vec3& w) const {
    return Ray{offset_origin(w), w, kInfinity, time};
  }
  // A ray from this point to `target`, stopping just short of it (for shadow rays).
  Ray spawn_ray_to(const Point3& target) const {
    Point3 o = offset_origin(target - p);
    Vec3 d = target - o;
    return Ray{o, d, 1 - kShadowEpsilon, time};
  }
  // The medium a ray leaving towards `w` travels in, when it arrived in `current`.
  const Medium* medium_towards(const Vec3& w, const Medium* current) const {
    if (!media) return current;
    return dot(w, n) > 0 ? media->outside : media->inside;
  }
  Point3 offset_origin(const Vec3& w) const {
    float scale = kOffsetScale * std::max(1.0f, max_component(abs(p)));
    return p + face_forward(n, w) * scale;
  }

  static constexpr float kOffsetScale = 1e-4f;
  static constexpr float kShadowEpsilon = 1e-4f;
};

}  // namespace entropic
