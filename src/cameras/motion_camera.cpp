#include "cameras/motion_camera.h"

#include <algorithm>

namespace entropic {

namespace {

// The affine map of the matrix blended linearly between a and b: exact for moving and
// scaling cameras; a rotating one turns along the chord (pbrt-v4 interpolates rotations by
// quaternions), which is close for the small turns of a shutter interval.
Point3 blend_point(const Matrix4& a, const Matrix4& b, float t, const Point3& p) {
  Point3 r;
  for (int i = 0; i < 3; ++i) {
    float row[4];
    for (int j = 0; j < 4; ++j) row[j] = a.m[i][j] + (b.m[i][j] - a.m[i][j]) * t;
    r[i] = row[0] * p.x + row[1] * p.y + row[2] * p.z + row[3];
  }
  return r;
}

}  // namespace

MotionCamera::MotionCamera(std::shared_ptr<const Camera> inner, Shutter shutter,
                           TransformTimes times, const Transform& start, const Transform& end)
    : inner_(std::move(inner)), shutter_(shutter), times_(times),
      moves_(!(start.matrix() == end.matrix())), start_(start.matrix()), end_(end.matrix()) {}

float MotionCamera::ray_time(float sample_time) const {
  double t = shutter_.open + (shutter_.close - shutter_.open) * double(sample_time);
  if (!(times_.end > times_.start)) return 0;
  return float(std::clamp((t - times_.start) / (times_.end - times_.start), 0.0, 1.0));
}

std::optional<Ray> MotionCamera::generate_ray(const CameraSample& sample) const {
  std::optional<Ray> ray = inner_->generate_ray(sample);
  if (!ray) return ray;
  ray->time = ray_time(sample.time);
  if (moves_) {
    Point3 o = blend_point(start_, end_, ray->time, ray->o);
    Point3 ahead = blend_point(start_, end_, ray->time, ray->o + ray->d);
    ray->o = o;
    ray->d = normalize(ahead - o);
  }
  return ray;
}

}  // namespace entropic
