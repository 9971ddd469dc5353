#include "cameras/projective.h"

#include "core/sampling.h"

namespace entropic {

RasterToScreen::RasterToScreen(const Bounds2& window, Point2i resolution)
    : origin_(window.min.x, window.max.y),
      step_((window.max.x - window.min.x) / resolution.x,
            (window.max.y - window.min.y) / resolution.y) {}

std::vector<ParamSpec> projective_param_specs() {
  std::vector<ParamSpec> specs{
      {"screenwindow", "float", "",
       "xmin xmax ymin ymax of the screen; default [-1, 1] on the shorter image axis"},
      {"frameaspectratio", "float", "", "width / height of the default screen window "
                                        "(default: that of the image)"},
      {"lensradius", "float", "0", "thin-lens aperture radius (0: pinhole)"},
      {"focaldistance", "float", "1000000", "distance to the plane in focus"},
  };
  std::vector<ParamSpec> shutter = shutter_param_specs();
  specs.insert(specs.end(), shutter.begin(), shutter.end());
  return specs;
}

ProjectiveParams read_projective_params(const ParamDict& params, Point2i resolution) {
  ProjectiveParams out;
  float frame = params.get_float("frameaspectratio", float(resolution.x) / resolution.y);
  if (!(frame > 0))
    throw_error(params.find("frameaspectratio")->loc, "'frameaspectratio' must be positive");
  if (frame > 1)
    out.screen_window = Bounds2{{-frame, -1}, {frame, 1}};
  else
    out.screen_window = Bounds2{{-1, -1 / frame}, {1, 1 / frame}};
  if (const Parameter* p = params.find("screenwindow")) {
    std::vector<float> sw = params.get_floats("screenwindow");
    if (sw.size() != 4)
      throw_error(p->loc, "'screenwindow' needs 4 values (xmin xmax ymin ymax), got {}",
                  sw.size());
    if (!(sw[0] < sw[1] && sw[2] < sw[3]))
      throw_error(p->loc, "'screenwindow' must have xmin < xmax and ymin < ymax");
    out.screen_window = Bounds2{{sw[0], sw[2]}, {sw[1], sw[3]}};
  }

  out.lens.radius = params.get_float("lensradius", 0);
  out.lens.focal_distance = params.get_float("focaldistance", 1e6f);
  if (!(out.lens.radius >= 0))
    throw_error(params.find("lensradius")->loc, "'lensradius' must be >= 0");
  if (!(out.lens.focal_distance > 0))
    throw_error(params.find("focaldistance")->loc, "'focaldistance' must be positive");

  read_shutter_params(params);
  return out;
}

Ray thin_lens_ray(const ThinLens& lens, const Point3& origin, const Vec3& dir, Point2 u_lens) {
  if (lens.radius == 0) return Ray{origin, normalize(dir)};
  Point2 lens_offset = sample_uniform_disk_concentric(u_lens) * lens.radius;
  Point3 focus = origin + dir * (lens.focal_distance / dir.z);
  Point3 o(origin.x + lens_offset.x, origin.y + lens_offset.y, 0);
  return Ray{o, normalize(focus - o)};
}

Ray to_world(const Transform& camera_to_world, const Ray& r) {
  return Ray{camera_to_world.point(r.o), normalize(camera_to_world.vector(r.d))};
}

}  // namespace entropic
