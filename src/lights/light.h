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
#include "lights/light_bounds.h"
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
  Normal3 n_light = {};  // surface normal there (area lights); zero for the others
};

// A ray of emitted light, for paths that start on lights (bdpt's light subpaths).
struct LightLeSample {
  RGB L;           // radiance (area, distant, infinite) or intensity (point, spot) along ray
  Ray ray;         // leaving the light, unit direction
  Normal3 n;       // surface normal at the ray's origin (area lights); zero for the others
  float pdf_pos;   // of the origin: per area; 1 for point and spot lights
  float pdf_dir;   // of the direction: per solid angle; 1 for distant lights
  Point2 uv = {};  // surface coordinates of the origin (area lights: what alpha masks look up)
};

// The two densities of sample_le() for a given ray.
struct LightLePdf {
  float pos = 0, dir = 0;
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
  // Where and how the light emits, for the BVH light sampler; nothing for lights at infinity
  // (distant and infinite), which it samples apart from the others.
  virtual std::optional<LightBounds> bounds() const { return std::nullopt; }
  virtual std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, Point2 u) const = 0;
  // Solid-angle pdf of sample_li producing direction `wi`. For area lights `hit` is the surface
  // the ray reached; for infinite lights it is null. Delta lights return 0.
  virtual float pdf_li(const LightSampleContext& ctx, const Vec3& wi,
                       const SurfaceInteraction* hit) const = 0;
  // A ray of emitted light from two uniform samples (u_pos places its origin, u_dir its
  // direction), as pbrt-v4's SampleLe does it: area lights pick a point by area and a
  // cosine-distributed direction, point and spot lights a uniform direction (in the cone),
  // distant and infinite lights an origin on the disk of the scene's bounding sphere that
  // faces the direction. Nothing where the sample emits nothing.
  virtual std::optional<LightLeSample> sample_le(Point2 u_pos, Point2 u_dir) const = 0;
  // The densities of sample_le() emitting from `p` (area lights: a point of the surface with
  // normal `n`) along unit direction `w`. Delta positions have pdf_pos 0, delta directions
  // pdf_dir 0, as in pbrt-v4.
  virtual LightLePdf pdf_le(const Point3& p, const Normal3& n, const Vec3& w) const = 0;
  // Area lights: radiance leaving surface point (p, n, uv) towards w.
  virtual RGB L(const Point3& p, const Normal3& n, Point2 uv, const Vec3& w) const;
  // Infinite lights: radiance arriving along a ray that escapes the scene.
  virtual RGB Le(const Ray& ray) const;
  // Called once the scene bounds are known (distant and infinite lights need them).
  virtual void preprocess(const Bounds3& scene_bounds);

  // The media light leaves into (pbrt-v4's light MediumInterface), where bdpt's light
  // subpaths start: an area light's shape's two sides, for point and spot lights the outside
  // medium current at LightSource, vacuum for distant and infinite lights. `n` is the
  // surface normal at the emitting point (zero off surfaces); `w` the emitted direction.
  void set_media(const MediumInterface& media) { media_ = media; }
  const Medium* medium_towards(const Normal3& n, const Vec3& w) const {
    return dot(w, n) < 0 ? media_.inside : media_.outside;
  }

 private:
  MediumInterface media_;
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
