// Light sources. Lights created by LightSource directives register here by pbrt name; area
// lights ("diffuse") are created per emitting primitive by the AreaLightSource registry.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/interaction.h"
#include "core/registry.h"
#include "core/rgb.h"
#include "core/transform.h"
#include "textures/texture.h"

namespace entropic {

class Geometry;

enum class LightType { DeltaPosition, DeltaDirection, Area, Infinite };

// The point being lit. `n` is zero when the point is not on a surface.
struct LightSampleContext {
  Point3 p;
  Normal3 n;
  Normal3 ns;
};

struct LightLiSample {
  RGB L;          // incident radiance at the reference point, before the pdf division
  Vec3 wi;        // unit direction from the reference point towards the light
  float pdf = 0;  // solid-angle density (1 for delta lights)
  Point3 p_light; // point on the light, for the shadow ray (far away for distant/infinite)
};

class Light {
 public:
  virtual ~Light() = default;
  virtual LightType type() const = 0;
  bool is_delta() const {
    return type() == LightType::DeltaPosition || type() == LightType::DeltaDirection;
  }
  // Total emitted power, used to choose lights in proportion to it.
  virtual RGB phi() const = 0;
  virtual std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, Point2 u) const = 0;
  // Solid-angle pdf of sample_li producing direction `wi`. For area lights `hit` is the surface
  // the ray reached; for infinite lights it is null. Delta lights return 0.
  virtual float pdf_li(const LightSampleContext& ctx, const Vec3& wi,
                       const SurfaceInteraction* hit) const = 0;
  // Area lights: radiance leaving surface point (p, n, uv) towards w.
  virtual RGB L(const Point3& p, const Normal3& n, Point2 uv, const Vec3& w) const;
  // Infinite lights: radiance arriving along a ray that escapes the scene.
  virtual RGB Le(const Ray& ray) const;
  // Called once the scene bounds are known (distant and infinite lights need them).
  virtual void preprocess(const Bounds3& scene_bounds);
};

struct LightContext {
  Transform light_to_world;  // the CTM at the LightSource directive
  std::string search_directory;
};

using LightRegistry = Registry<std::shared_ptr<Light>, LightContext>;
LightRegistry& light_registry();

// One emitting primitive of a shape with an AreaLightSource.
struct AreaLightContext {
  std::shared_ptr<const Geometry> geometry;
  int primitive = 0;
  Transform object_to_world;
  std::string search_directory;
  std::shared_ptr<const Texture> alpha = nullptr;  // the shape's cut-out; null: opaque
  float shape_area = 0;  // of all the geometry's primitives, which share a "power"
};

using AreaLightRegistry = Registry<std::shared_ptr<Light>, AreaLightContext>;
AreaLightRegistry& area_light_registry();

}  // namespace entropic
