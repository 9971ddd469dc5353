// pbrt-v4's "cylinder" shape: the side of a cylinder about the z axis for z in [zmin, zmax],
// optionally cut in phi, normals pointing away from the axis. Parameterisation as in
// pbrt-v4: u = phi / phimax, v = (z - zmin) / (zmax - zmin).
#include <numbers>

#include "shapes/analytic_geometry.h"

namespace entropic {

namespace {

class CylinderSurface {
 public:
  CylinderSurface(double radius, double zmin, double zmax, double phimax_degrees)
      : r_(radius), z_min_(std::min(zmin, zmax)), z_max_(std::max(zmin, zmax)),
        phi_max_(std::clamp(phimax_degrees, 0.0, 360.0) * std::numbers::pi / 180) {}

  Bounds3 bounds() const {
    return Bounds3{Point3(float(-r_), float(-r_), float(z_min_)),
                   Point3(float(r_), float(r_), float(z_max_))};
  }
  double area() const { return (z_max_ - z_min_) * r_ * phi_max_; }

  std::optional<double> intersect(const Vec3d& o, const Vec3d& d, double tmin, double tmax) const {
    double t[2];
    if (!ray_ball_roots(Vec3d(o.x, o.y, 0), Vec3d(d.x, d.y, 0), r_, &t[0], &t[1]))
      return std::nullopt;
    for (double ti : t) {
      if (!(ti > tmin && ti < tmax)) continue;
      Vec3d p = o + d * ti;
      if (p.z < z_min_ || p.z > z_max_) continue;
      if (phi_max_ < 2 * std::numbers::pi && azimuth(p.x, p.y) > phi_max_) continue;
      return ti;
    }
    return std::nullopt;
  }

  LocalPoint point(const Vec3d& hit) const {
    double scale = r_ / std::sqrt(hit.x * hit.x + hit.y * hit.y);
    double x = hit.x * scale, y = hit.y * scale;
    LocalPoint lp;
    lp.p = Point3(float(x), float(y), float(hit.z));
    lp.n = Normal3(float(x / r_), float(y / r_), 0);
    lp.dpdu = Vec3(float(-phi_max_ * y), float(phi_max_ * x), 0);
    lp.dpdv = Vec3(0, 0, float(z_max_ - z_min_));
    lp.dndu = lp.dpdu / float(r_);  // the normal (x, y, 0) / r turns with phi only
    lp.uv = Point2(float(azimuth(x, y) / phi_max_), float((hit.z - z_min_) / (z_max_ - z_min_)));
    return lp;
  }

  LocalPoint sample(Point2 u) const {
    double z = z_min_ + u.x * (z_max_ - z_min_);
    double phi = u.y * phi_max_;
    return point(Vec3d(r_ * std::cos(phi), r_ * std::sin(phi), z));
  }

 private:
  double r_, z_min_, z_max_, phi_max_;
};

std::vector<std::shared_ptr<Geometry>> create_cylinder(const ParamDict& params,
                                                       const ShapeContext& ctx) {
  float radius = params.get_float("radius", 1);
  float zmin = params.get_float("zmin", -1);
  float zmax = params.get_float("zmax", 1);
  float phimax = params.get_float("phimax", 360);
  if (!(radius > 0))
    throw_error(params.find("radius")->loc, "cylinder \"radius\" must be positive");
  if (zmin == zmax) throw_error(params.loc(), "cylinder \"zmin\" and \"zmax\" are equal ({})", zmin);
  if (!(phimax > 0))
    throw_error(params.find("phimax")->loc, "cylinder \"phimax\" must be positive");
  return {std::make_shared<AnalyticGeometry<CylinderSurface>>(
      CylinderSurface(radius, zmin, zmax, phimax), ctx)};
}

const Registrar kRegistrar(
    shape_registry(),
    PluginInfo{"", "cylinder", "Open cylinder about the z axis",
               {{"radius", "float", "1", "cylinder radius"},
                {"zmin", "float", "-1", "lower end in z"},
                {"zmax", "float", "1", "upper end in z"},
                {"phimax", "float", "360", "maximum azimuth in degrees"}}},
    create_cylinder);

}  // namespace

}  // namespace entropic
