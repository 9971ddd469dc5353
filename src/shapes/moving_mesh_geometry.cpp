#include "shapes/moving_mesh_geometry.h"

#include <stdexcept>

namespace entropic {

namespace {

Vec3 blend(const Vec3& a, const Vec3& b, float t) { return a + (b - a) * t; }
Vec3 blend_unit(const Vec3& a, const Vec3& b, float t) {
  Vec3 v = blend(a, b, t);
  return length_squared(v) > 0 ? normalize(v) : a;
}

}  // namespace

MovingMeshGeometry::MovingMeshGeometry(std::shared_ptr<const Geometry> start,
                                       std::shared_ptr<const Geometry> end)
    : start_(std::move(start)), end_(std::move(end)) {
  bounds_.expand(start_->bounds());
  bounds_.expand(end_->bounds());
}

SurfaceInteraction MovingMeshGeometry::interaction(int prim, const Ray& ray,
                                                   const PrimitiveHit& hit) const {
  SurfaceInteraction a = start_->interaction(prim, ray, hit);
  SurfaceInteraction b = end_->interaction(prim, ray, hit);
  float t = ray.time;
  a.p = blend(a.p, b.p, t);
  a.n = blend_unit(a.n, b.n, t);
  a.ns = face_forward(blend_unit(a.ns, b.ns, t), a.n);
  a.dpdu = blend(a.dpdu, b.dpdu, t);
  a.dpdv = blend(a.dpdv, b.dpdv, t);
  a.dndu = blend(a.dndu, b.dndu, t);
  a.dndv = blend(a.dndv, b.dndv, t);
  return a;
}

ShapeSample MovingMeshGeometry::sample(int, Point2) const {
  throw std::logic_error("moving meshes are not sampled (the builder refuses moving lights)");
}

}  // namespace entropic
