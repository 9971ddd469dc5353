// The ray-query back end: every ray query of the renderer goes through Embree here.
// This header and polygon_crossings.h (every crossing of global lines) are the only ones that
// know the accelerator exists; <embree3/rtcore.h> is included only by their sources (and by
// embree_device.h, which only those sources include).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/interaction.h"
#include "shapes/shape.h"
#include "textures/texture.h"

namespace entropic {

// One geometry with what its hits carry: a material and, for emitters, one light per primitive.
struct Primitive {
  std::shared_ptr<const Geometry> geometry;
  const Material* material = nullptr;
  std::vector<const Light*> area_lights;  // empty, or geometry->primitive_count() entries
  bool one_sided = false;  // rays that reach the back of the geometric normal pass through
  // pbrt-v4's cut-out opacity: a hit where it is a < 1 is kept when a hash of the ray is
  // below a (so a = 0 is never hit, and a ray meets the same surface every time). Null:
  // opaque. Evaluated in the geometry's own space (instance space inside an instance).
  std::shared_ptr<const Texture> alpha = nullptr;
  // False for surfaces without a BSDF (Material::has_bsdf): occluded() ignores them, while
  // intersect() still reports them (the integrator continues the ray through).
  bool blocks_shadow_rays = true;
  FileLoc loc = {};  // the Shape directive, for messages about the primitive after the build
  MediumInterface media = {};  // the MediumInterface current at the Shape directive
  std::string group = {};      // the shape's group (an MGF object), or empty
};

// A ray of a packet query and what it met: the closest hit with t in [tnear, tfar], named
// by its world geometry (a world primitive index, or world count + placement index for a
// hit inside an instance) and primitive; geometry -1 for none.
struct PacketRay {
  Point3 o;
  Vec3 d;
  float tnear = 0, tfar = kInfinity;
};
struct PacketHit {
  float t = 0;
  int geometry = -1, primitive = -1;
};

// A primitive with where it sits: instanced ones are in instance space.
struct PlacedPrimitive {
  const Primitive* primitive;
  Transform to_world;    // identity for world primitives
  std::string instance;  // the ObjectInstance it belongs to; empty for world primitives
};

struct InstancePlacement {
  std::string name;
  Transform instance_to_world;   // at the start time
  // A moving instance's poses at equally spaced times over [0, 1], which Embree blends
  // linearly between; empty for an instance that does not move.
  std::vector<Transform> steps = {};
  // False for the instance a moving analytic shape is placed by (the scene builder's, not an
  // ObjectInstance): its primitives belong to no named instance (PlacedPrimitive::instance).
  bool named = true;
};

class EmbreeScene {
 public:
  // `instances` maps ObjectBegin names to their primitives (in instance space); `placements`
  // are the ObjectInstance uses. Throws std::runtime_error on an Embree error.
  EmbreeScene(std::vector<Primitive> world,
              std::map<std::string, std::vector<Primitive>> instances,
              std::vector<InstancePlacement> placements);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Closest hit with t in (0, ray.tmax), in world space, with material and area light set.
  std::optional<SurfaceInteraction> intersect(const Ray& ray) const;
  // True if a primitive that blocks shadow rays lies on the segment t in (0, ray.tmax).
  bool occluded(const Ray& ray) const;
  // Up to kPacketSize rays traced together (an Embree ray stream, rtcIntersect1M), for many
  // independent queries that need only which primitive each ray meets (global lines).
  static constexpr int kPacketSize = 16;
  void intersect_packet(std::span<const PacketRay> rays, std::span<PacketHit> hits) const;
  Bounds3 bounds() const;
  // Every primitive of the scene, world primitives first, then each instance placement's.
  std::vector<PlacedPrimitive> placed_primitives() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace entropic
