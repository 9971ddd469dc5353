#include "shapes/shape.h"

#include <stdexcept>

namespace entropic {

ShapeRegistry& shape_registry() {
  static ShapeRegistry registry(
      "shape",
      {{"alpha", "float texture", "1",
        "cut-out opacity: 0 is invisible, a fraction lets that share of rays through"},
       {"onesided", "bool", "false",
        "entropic: invisible from the back of the geometric normal (MGF sides 1)"}});
  return registry;
}

bool shape_is_one_sided(const ParamDict& params) { return params.get_bool("onesided", false); }

Normal3 Geometry::hit_normal(int prim, const Ray& ray, const PrimitiveHit& hit) const {
  return interaction(prim, ray, hit).n;
}

std::optional<PrimitiveHit> Geometry::intersect(int, const Ray&, float) const {
  throw std::logic_error("Geometry::intersect called on a geometry Embree intersects natively");
}

Bounds3 Geometry::primitive_bounds(int) const {
  throw std::logic_error(
      "Geometry::primitive_bounds called on a geometry Embree intersects natively");
}

SurfaceBounds Geometry::surface_bounds(int) const {
  return {bounds(), DirectionCone::everywhere()};
}

SurfaceInteraction surface_interaction(const Ray& ray, float t, const Point3& p, const Normal3& n,
                                       const Normal3& ns, const SurfaceDerivatives& d, Point2 uv) {
  SurfaceInteraction si;
  si.p = p;
  si.t = t;
  si.n = n;
  si.ns = ns;
  si.dpdu = d.dpdu;
  si.dpdv = d.dpdv;
  si.dndu = d.dndu;
  si.dndv = d.dndv;
  if (!(length_squared(cross(si.dpdu, si.n)) > 0))
    coordinate_system(si.n, &si.dpdu, &si.dpdv);
  else if (!(length_squared(cross(si.dpdv, si.n)) > 0))
    si.dpdv = cross(si.n, si.dpdu);
  si.uv = uv;
  si.wo = -normalize(ray.d);
  si.time = ray.time;
  return si;
}

void orthogonal_shading_tangents(const Normal3& ns, Vec3* dpdu, Vec3* dpdv) {
  *dpdv = cross(ns, *dpdu);
  if (length_squared(*dpdv) > 0)
    *dpdu = cross(*dpdv, ns);
  else
    coordinate_system(ns, dpdu, dpdv);
}

Normal3 normal_derivative_to_world(const Transform& to_world, const Normal3& n, const Normal3& dn) {
  Normal3 m = to_world.normal(n), dm = to_world.normal(dn);
  float len = length(m);
  if (!(len > 0)) return Normal3(0, 0, 0);
  Normal3 nw = m / len;
  return (dm - nw * dot(nw, dm)) / len;
}

void transform_vertices(const Transform& object_to_world, std::vector<Point3>* positions,
                        std::vector<Normal3>* normals) {
  for (Point3& p : *positions) p = object_to_world.point(p);
  for (Normal3& n : *normals) {
    n = object_to_world.normal(n);
    if (length_squared(n) > 0) n = normalize(n);
  }
}

float Geometry::total_area() const {
  double sum = 0;
  for (size_t i = 0; i < primitive_count(); ++i) sum += area(int(i));
  return float(sum);
}

float Geometry::pdf_area(int prim, const SurfaceInteraction&) const { return 1 / area(prim); }

std::optional<ShapeSample> Geometry::sample_solid_angle(int prim, const Point3& ref,
                                                        Point2 u) const {
  ShapeSample s = sample(prim, u);
  Vec3 to_light = s.p - ref;
  float dist2 = length_squared(to_light);
  if (dist2 == 0) return std::nullopt;
  // dA = dist^2 / |cos theta_light| dOmega.
  float cos_light = std::abs(dot(s.n, to_light)) / std::sqrt(dist2);
  if (cos_light == 0) return std::nullopt;
  s.pdf *= dist2 / cos_light;
  if (!std::isfinite(s.pdf)) return std::nullopt;
  return s;
}

float Geometry::pdf_solid_angle(int prim, const Point3& ref, const SurfaceInteraction& hit) const {
  Vec3 to_light = hit.p - ref;
  float dist2 = length_squared(to_light);
  if (dist2 == 0) return 0;
  float cos_light = std::abs(dot(hit.n, to_light)) / std::sqrt(dist2);
  if (cos_light == 0) return 0;
  float pdf = pdf_area(prim, hit) * dist2 / cos_light;
  return std::isfinite(pdf) ? pdf : 0;
}

}  // namespace entropic
