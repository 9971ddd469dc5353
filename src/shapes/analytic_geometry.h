// Analytic surfaces (sphere, disk, cylinder) as Geometry: Embree calls intersect() through
// its user-geometry callback; the surface itself is defined in object space by a plain class
// (no virtual calls), placed in the world by an ObjectFrame.
#pragma once

#include <optional>

#include "shapes/object_frame.h"
#include "shapes/shape.h"
#include "shapes/vec3d.h"

namespace entropic {

// A point on an analytic surface in object space; n is the unit outward normal, dndu and dndv
// its derivatives.
struct LocalPoint {
  Point3 p;
  Normal3 n;
  Vec3 dpdu, dpdv;
  Normal3 dndu, dndv;
  Point2 uv;
};

// Both ray parameters t0 <= t1 where |o + t d| = r, false if the ray misses. The
// discriminant is formed as 4a (r^2 - |o - (b / 2a) d|^2), which keeps its precision when
// the ray passes far from the centre (the form pbrt-v4 uses for quadrics). Used for spheres
// in 3D and for cylinders with z zeroed.
bool ray_ball_roots(const Vec3d& o, const Vec3d& d, double r, double* t0, double* t1);

// phi = atan2(y, x) in [0, 2 pi).
double azimuth(double x, double y);

// `Surface` provides, in object space:
//   Bounds3 bounds() const;  double area() const;
//   std::optional<double> intersect(const Vec3d& o, const Vec3d& d, double tmin, double tmax) const;
//   LocalPoint point(const Vec3d& p) const;  // the surface point at (or next to) p
//   LocalPoint sample(Point2 u) const;       // uniformly distributed by object-space area
template <typename Surface>
class AnalyticGeometry : public Geometry {
 public:
  AnalyticGeometry(const Surface& surface, const ShapeContext& ctx)
      : surface_(surface), frame_(ctx), bounds_(frame_.bounds_to_world(surface.bounds())),
        area_(world_area()) {}

  size_t primitive_count() const final { return 1; }
  Bounds3 bounds() const final { return bounds_; }
  Bounds3 primitive_bounds(int) const final { return bounds_; }

  std::optional<PrimitiveHit> intersect(int, const Ray& ray, float tmin) const final {
    std::optional<double> t = surface_.intersect(frame_.point_to_object(ray.o),
                                                 frame_.vector_to_object(ray.d), tmin, ray.tmax);
    if (!t) return std::nullopt;
    return PrimitiveHit{float(*t), 0, 0};
  }

  SurfaceInteraction interaction(int, const Ray& ray, const PrimitiveHit& hit) const final {
    Vec3d o = frame_.point_to_object(ray.o), d = frame_.vector_to_object(ray.d);
    // hit.t went through float; solving again in a window around it recovers the root in
    // double precision, which keeps hit points accurate far from the origin.
    double t = hit.t, window = 1e-6 * std::abs(t) + 1e-12;
    t = surface_.intersect(o, d, t - window, t + window).value_or(t);
    LocalPoint lp = surface_.point(o + d * t);
    Normal3 n = frame_.normal_to_world(lp.n);
    SurfaceDerivatives derivatives{frame_.vector_to_world(lp.dpdu), frame_.vector_to_world(lp.dpdv),
                         frame_.normal_derivative_to_world(lp.n, lp.dndu),
                         frame_.normal_derivative_to_world(lp.n, lp.dndv)};
    return surface_interaction(ray, hit.t, frame_.point_to_world(lp.p), n, n, derivatives,
                               lp.uv);
  }

  float area(int) const final { return area_; }

  ShapeSample sample(int, Point2 u) const final {
    LocalPoint lp = surface_.sample(u);
    return world_sample(lp, 1 / float(surface_.area() * frame_.area_scale(lp.n)));
  }

  float pdf_area(int, const SurfaceInteraction& hit) const final {
    return 1 / float(surface_.area() * frame_.area_scale(frame_.normal_to_object(hit.n)));
  }

 protected:
  const Surface& surface() const { return surface_; }
  const ObjectFrame& frame() const { return frame_; }
  ShapeSample world_sample(const LocalPoint& lp, float pdf) const {
    return ShapeSample{frame_.point_to_world(lp.p), frame_.normal_to_world(lp.n), lp.uv, pdf};
  }

 private:
  // Exact for similarity transforms; otherwise the object area times the mean area scale
  // over a stratified grid of uniform samples (a midpoint rule in sample space).
  float world_area() const {
    if (frame_.is_similarity()) return float(surface_.area() * frame_.area_scale({0, 0, 1}));
    constexpr int kGrid = 64;
    double sum = 0;
    for (int i = 0; i < kGrid; ++i)
      for (int j = 0; j < kGrid; ++j)
        sum += frame_.area_scale(surface_.sample({(i + 0.5f) / kGrid, (j + 0.5f) / kGrid}).n);
    return float(surface_.area() * sum / (kGrid * kGrid));
  }

  Surface surface_;
  ObjectFrame frame_;
  Bounds3 bounds_;
  float area_;
};

}  // namespace entropic
