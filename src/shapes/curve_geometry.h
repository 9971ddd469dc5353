// pbrt-v4's curves as Geometry: cubic Bézier segments that Embree intersects natively (flat
// curves facing the ray, normal-oriented ribbons, round tubes); this class turns Embree's
// (segment, u) hits into SurfaceInteractions.
#pragma once

#include <memory>

#include "shapes/shape.h"

namespace entropic {

class CurveGeometry final : public Geometry {
 public:
  explicit CurveGeometry(CurveSegments world_segments);

  size_t primitive_count() const override { return segments_.segment_count(); }
  Bounds3 bounds() const override { return bounds_; }
  const CurveSegments* curves() const override { return &segments_; }
  // hit.u is the segment's curve parameter (Embree's); the normal is the flat curve's towards
  // the ray, the ribbon's interpolated normal, or the tube's outward normal, each made
  // perpendicular to the curve. uv is pbrt-v4's: u along the whole curve, v across it.
  SurfaceInteraction interaction(int prim, const Ray& ray, const PrimitiveHit& hit) const override;
  // pbrt-v4's Curve::Area: the segment's length times its mean width.
  float area(int prim) const override { return areas_[prim]; }
  // pbrt-v4 cannot sample curves either: the scene builder refuses curves as area lights.
  ShapeSample sample(int prim, Point2 u) const override;

 private:
  struct Point {
    Point3 p;
    Vec3 dpdu;  // along the segment's own parameter
    float radius;
  };
  Point evaluate(int prim, float u) const;

  CurveSegments segments_;
  std::vector<float> areas_;
  Bounds3 bounds_;
};

}  // namespace entropic
