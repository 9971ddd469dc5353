// Every crossing of a ray with a set of planar polygons, from one Embree traversal: global
// lines (thesis §2.6.1) need each surface a line passes through, not only the closest.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "scene/embree_scene.h"

namespace entropic {

// A polygon a ray crosses: its index in the constructor's list, the distance along the ray
// and the normal of the polygon's plane, not normalised, on the side its corners wind
// counter-clockwise around (as Embree computed it for the hit).
struct PolygonHit {
  float t = 0;
  int polygon = -1;
  Vec3 normal;
};

// A scene of its own rather than EmbreeScene's triangle meshes: the polygons go to Embree as
// quads (a triangle repeats its third corner), half the primitives of two triangles each,
// and only this scene pays for the filter that collects hits.
class PolygonCrossings {
 public:
  // Convex planar polygons of 3 or 4 corners (corners[3] unused for triangles).
  struct Polygon {
    std::array<Point3, 4> corners;
    int corner_count = 3;
  };
  // Throws std::runtime_error on an Embree error.
  explicit PolygonCrossings(std::span<const Polygon> polygons);
  ~PolygonCrossings();
  PolygonCrossings(const PolygonCrossings&) = delete;
  PolygonCrossings& operator=(const PolygonCrossings&) = delete;

  // Every polygon hit with t in [tnear, tfar], from either side, appended to `hits` in no
  // particular order: a filter records each hit Embree offers and rejects it, so that
  // traversal goes on behind it. A ray through a quad's diagonal may report it twice.
  void intersect_every(const PacketRay& ray, std::vector<PolygonHit>* hits) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace entropic
