// pbrt-v4's "disk" shape: an annulus in the plane z = height, facing +z, optionally cut in
// phi. Parameterisation as in pbrt-v4: u = phi / phimax, v = (radius - r) / (radius - innerradius).
#include <numbers>

#include "shapes/analytic_geometry.h"

namespace entropic {

namespace {

class DiskSurface {
 public:
  DiskSurface(double height, double radius, double inner_radius, double phimax_degrees)
      : h_(height), r_(radius), ri_(inner_radius),
        phi_max_(std::clamp(phimax_degrees, 0.0, 360.0) * std::numbers::pi / 180) {}

  Bounds3 bounds() const {
    return Bounds3{Point3(float(-r_), float(-r_), float(h_)), Point3(float(r_), float(r_), float(h_))};
  }
  double area() const { return phi_max_ * 0.5 * (r_ * r_ - ri_ * ri_); }

  std::optional<double> intersect(const Vec3d& o, const Vec3d& d, double tmin, double tmax) const {
    if (d.z == 0) return std::nullopt;
    double t = (h_ - o.z) / d.z;
    if (!(t > tmin && t < tmax)) return std::nullopt;
    double x = o.x + t * d.x, y = o.y + t * d.y;
    double dist2 = x * x + y * y;
    if (dist2 > r_ * r_ || dist2 < ri_ * ri_) return std::nullopt;
    if (phi_max_ < 2 * std::numbers::pi && azimuth(x, y) > phi_max_) return std::nullopt;
    return t;
  }

  LocalPoint point(const Vec3d& hit) const {
    double r_hit = std::sqrt(hit.x * hit.x + hit.y * hit.y);
    LocalPoint lp;
    lp.p = Point3(float(hit.x), float(hit.y), float(h_));
    lp.n = Normal3(0, 0, 1);
    lp.dpdu = Vec3(float(-phi_max_ * hit.y), float(phi_max_ * hit.x), 0);
    // v grows inwards; the normal is constant (dndu = dndv = 0).
    if (r_hit > 0)
      lp.dpdv = Vec3(float(hit.x * (ri_ - r_) / r_hit), float(hit.y * (ri_ - r_) / r_hit), 0);
    lp.uv = Point2(float(azimuth(hit.x, hit.y) / phi_max_),
                   r_ > ri_ ? float((r_ - r_hit) / (r_ - ri_)) : 0.0f);
    return lp;
  }

  LocalPoint sample(Point2 u) const {
    double r = std::sqrt(ri_ * ri_ + u.x * (r_ * r_ - ri_ * ri_));  // uniform by area
    double phi = u.y * phi_max_;
    return point(Vec3d(r * std::cos(phi), r * std::sin(phi), h_));
  }

 private:
  double h_, r_, ri_, phi_max_;
};

std::vector<std::shared_ptr<Geometry>> create_disk(const ParamDict& params, const ShapeContext& ctx) {
  float height = params.get_float("height", 0);
  float radius = params.get_float("radius", 1);
  float inner = params.get_float("innerradius", 0);
  float phimax = params.get_float("phimax", 360);
  if (!(radius > 0)) throw_error(params.find("radius")->loc, "disk \"radius\" must be positive");
  if (!(inner >= 0 && inner < radius))
    throw_error(params.find("innerradius")->loc,
                "disk \"innerradius\" must be in [0, radius) (radius is {})", radius);
  if (!(phimax > 0)) throw_error(params.find("phimax")->loc, "disk \"phimax\" must be positive");
  return {std::make_shared<AnalyticGeometry<DiskSurface>>(DiskSurface(height, radius, inner, phimax),
                                                          ctx)};
}

const Registrar kRegistrar(
    shape_registry(),
    PluginInfo{"", "disk", "Disk or annulus in the plane z = height, facing +z",
               {{"height", "float", "0", "z of the disk's plane"},
                {"radius", "float", "1", "outer radius"},
                {"innerradius", "float", "0", "inner radius (an annulus if positive)"},
                {"phimax", "float", "360", "maximum azimuth in degrees"}}},
    create_disk);

}  // namespace

}  // namespace entropic
