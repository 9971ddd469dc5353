// pbrt-v4's "sphere" shape: a sphere about the object-space origin, optionally cut to
// z in [zmin, zmax] and phi in [0, phimax]. Parameterisation as in pbrt-v4:
// u = phi / phimax, v = (theta - theta(zmin)) / (theta(zmax) - theta(zmin)).
#include <numbers>

#include "shapes/analytic_geometry.h"

namespace entropic {

namespace {

class SphereSurface {
 public:
  SphereSurface(double radius, double zmin, double zmax, double phimax_degrees)
      : r_(radius),
        z_min_(std::clamp(std::min(zmin, zmax), -radius, radius)),
        z_max_(std::clamp(std::max(zmin, zmax), -radius, radius)),
        theta_z_min_(std::acos(std::clamp(z_min_ / radius, -1.0, 1.0))),
        theta_z_max_(std::acos(std::clamp(z_max_ / radius, -1.0, 1.0))),
        phi_max_(std::clamp(phimax_degrees, 0.0, 360.0) * std::numbers::pi / 180) {}

  bool is_full() const { return z_min_ <= -r_ && z_max_ >= r_ && phi_max_ >= 2 * std::numbers::pi; }
  double radius() const { return r_; }
  Bounds3 bounds() const {
    return Bounds3{Point3(float(-r_), float(-r_), float(z_min_)),
                   Point3(float(r_), float(r_), float(z_max_))};
  }
  // Archimedes: the area of a zone is proportional to its height.
  double area() const { return phi_max_ * r_ * (z_max_ - z_min_); }

  std::optional<double> intersect(const Vec3d& o, const Vec3d& d, double tmin, double tmax) const {
    double t[2];
    if (!ray_ball_roots(o, d, r_, &t[0], &t[1])) return std::nullopt;
    for (double ti : t)
      if (ti > tmin && ti < tmax && !clipped(o + d * ti)) return ti;
    return std::nullopt;
  }

  LocalPoint point(const Vec3d& hit) const {
    Vec3d p = hit * (r_ / length(hit));
    double phi = azimuth(p.x, p.y);  // atan2(0, 0) = 0 at the poles
    double theta = std::acos(std::clamp(p.z / r_, -1.0, 1.0));
    LocalPoint lp;
    lp.p = p.to_float();
    lp.n = (p * (1 / r_)).to_float();
    lp.dpdu = Vec3(float(-phi_max_ * p.y), float(phi_max_ * p.x), 0);
    double rxy = std::sqrt(p.x * p.x + p.y * p.y);
    double cos_phi = rxy > 0 ? p.x / rxy : 1, sin_phi = rxy > 0 ? p.y / rxy : 0;
    double theta_range = theta_z_max_ - theta_z_min_;
    lp.dpdv = Vec3(float(theta_range * p.z * cos_phi), float(theta_range * p.z * sin_phi),
                   float(-theta_range * rxy));
    // The unit normal is p / r, so its derivatives are the position's over r.
    lp.dndu = lp.dpdu / float(r_);
    lp.dndv = lp.dpdv / float(r_);
    lp.uv = Point2(float(phi / phi_max_),
                   float((theta - theta_z_min_) / (theta_z_max_ - theta_z_min_)));
    return lp;
  }

  LocalPoint sample(Point2 u) const {
    double z = z_min_ + u.x * (z_max_ - z_min_);  // uniform in z is uniform by area
    double phi = u.y * phi_max_;
    double rxy = std::sqrt(std::max(0.0, r_ * r_ - z * z));
    return point(Vec3d(rxy * std::cos(phi), rxy * std::sin(phi), z));
  }

 private:
  bool clipped(const Vec3d& p) const {
    return (z_min_ > -r_ && p.z < z_min_) || (z_max_ < r_ && p.z > z_max_) ||
           (phi_max_ < 2 * std::numbers::pi && azimuth(p.x, p.y) > phi_max_);
  }

  double r_, z_min_, z_max_, theta_z_min_, theta_z_max_, phi_max_;
};

// A full sphere seen from outside is sampled uniformly in the cone of directions it
// subtends; partial spheres, transforms that are not similarities and points inside fall
// back to area sampling.
class SphereGeometry final : public AnalyticGeometry<SphereSurface> {
 public:
  using AnalyticGeometry::AnalyticGeometry;

  std::optional<ShapeSample> sample_solid_angle(int prim, const Point3& ref,
                                                Point2 u) const override {
    std::optional<Cone> cone = view_cone(ref);
    if (!cone) return AnalyticGeometry::sample_solid_angle(prim, ref, u);
    // 1 - cos(theta) is sampled directly, which keeps precision for distant spheres.
    double one_minus_cos = u.x * cone->one_minus_cos_max;
    double cos_t = 1 - one_minus_cos, sin2_t = one_minus_cos * (2 - one_minus_cos);
    double phi = u.y * 2 * std::numbers::pi;
    Frame f = Frame::from_z(cone->axis.to_float());
    Vec3d w = cone->axis * cos_t +
              (Vec3d(f.x) * std::cos(phi) + Vec3d(f.y) * std::sin(phi)) * std::sqrt(sin2_t);
    // The near intersection of that direction with the sphere.
    double d = cone->distance, r = cone->radius;
    double s = d * cos_t - std::sqrt(std::max(0.0, r * r - d * d * sin2_t));
    Vec3d p_world = Vec3d(ref) + w * s;
    LocalPoint lp = surface().point(frame().point_to_object(p_world.to_float()));
    return world_sample(lp, float(1 / (2 * std::numbers::pi * cone->one_minus_cos_max)));
  }

  float pdf_solid_angle(int prim, const Point3& ref, const SurfaceInteraction& hit) const override {
    std::optional<Cone> cone = view_cone(ref);
    if (!cone) return AnalyticGeometry::pdf_solid_angle(prim, ref, hit);
    return float(1 / (2 * std::numbers::pi * cone->one_minus_cos_max));
  }

 private:
  struct Cone {
    Vec3d axis;  // unit, from ref towards the centre
    double distance, radius, one_minus_cos_max;
  };
  std::optional<Cone> view_cone(const Point3& ref) const {
    if (!surface().is_full() || !frame().is_similarity()) return std::nullopt;
    Vec3d to_center = Vec3d(frame().point_to_world({0, 0, 0})) - Vec3d(ref);
    double r = surface().radius() * frame().uniform_scale();
    double d = length(to_center);
    if (!(d > r * (1 + 1e-4))) return std::nullopt;
    double sin2_max = (r / d) * (r / d);
    // 1 - sqrt(1 - s) written without cancellation.
    double one_minus_cos_max = sin2_max / (1 + std::sqrt(1 - sin2_max));
    return Cone{to_center * (1 / d), d, r, one_minus_cos_max};
  }
};

std::vector<std::shared_ptr<Geometry>> create_sphere(const ParamDict& params,
                                                     const ShapeContext& ctx) {
  float radius = params.get_float("radius", 1);
  if (!(radius > 0)) throw_error(params.find("radius")->loc, "sphere \"radius\" must be positive");
  float zmin = params.get_float("zmin", -radius);
  float zmax = params.get_float("zmax", radius);
  float phimax = params.get_float("phimax", 360);
  if (!(phimax > 0)) throw_error(params.find("phimax")->loc, "sphere \"phimax\" must be positive");
  return {std::make_shared<SphereGeometry>(SphereSurface(radius, zmin, zmax, phimax), ctx)};
}

const Registrar kRegistrar(
    shape_registry(),
    PluginInfo{"", "sphere", "Sphere about the origin, optionally cut in z and phi",
               {{"radius", "float", "1", "sphere radius"},
                {"zmin", "float", "", "lower z cut; default -radius"},
                {"zmax", "float", "", "upper z cut; default radius"},
                {"phimax", "float", "360", "maximum azimuth in degrees"}}},
    create_sphere);

}  // namespace

}  // namespace entropic
