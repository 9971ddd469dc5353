// A triangle mesh under an animated transform: its vertices at the transforms' start and end
// times, which Embree interpolates linearly by the ray's time (two time steps). The hit
// record is the start pose's and the end pose's blended at that time: the same point, since
// Embree moves the vertices linearly; normals and tangents blended and renormalised.
#pragma once

#include <memory>

#include "shapes/triangle_mesh_geometry.h"

namespace entropic {

class MovingMeshGeometry final : public Geometry {
 public:
  // Both meshes have the same triangles (one shape placed by the two transforms).
  MovingMeshGeometry(std::shared_ptr<const Geometry> start, std::shared_ptr<const Geometry> end);

  size_t primitive_count() const override { return start_->primitive_count(); }
  Bounds3 bounds() const override { return bounds_; }
  const TriangleMesh* mesh() const override { return start_->mesh(); }
  const TriangleMesh* end_mesh() const override { return end_->mesh(); }
  SurfaceInteraction interaction(int prim, const Ray& ray, const PrimitiveHit& hit) const override;
  // The start pose's: the scene builder refuses moving area lights, the only users.
  float area(int prim) const override { return start_->area(prim); }
  ShapeSample sample(int prim, Point2 u) const override;

 private:
  std::shared_ptr<const Geometry> start_, end_;
  Bounds3 bounds_;
};

}  // namespace entropic
