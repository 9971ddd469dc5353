#include "shapes/object_frame.h"

namespace entropic {

ObjectFrame::ObjectFrame(const ShapeContext& ctx)
    : to_world_(ctx.object_to_world),
      flip_normals_(ctx.reverse_orientation != ctx.object_to_world.swaps_handedness()) {
  const auto& inv = to_world_.inverse_matrix().m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) to_object_[i][j] = inv[i][j];
  // The columns of the linear part must be orthogonal and of equal length.
  const auto& m = to_world_.matrix().m;
  Vec3 col[3];
  for (int j = 0; j < 3; ++j) col[j] = Vec3(m[0][j], m[1][j], m[2][j]);
  double det = dot(col[0], cross(col[1], col[2]));
  abs_det_ = float(std::abs(det));
  uniform_scale_ = float(std::cbrt(std::abs(det)));
  double s2 = double(uniform_scale_) * uniform_scale_, tolerance = 1e-5 * s2;
  similarity_ = true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(dot(col[i], col[j]) - (i == j ? s2 : 0)) > tolerance) similarity_ = false;
}

Vec3d ObjectFrame::point_to_object(const Point3& p) const {
  const auto& a = to_object_;
  return {a[0][0] * p.x + a[0][1] * p.y + a[0][2] * p.z + a[0][3],
          a[1][0] * p.x + a[1][1] * p.y + a[1][2] * p.z + a[1][3],
          a[2][0] * p.x + a[2][1] * p.y + a[2][2] * p.z + a[2][3]};
}

Vec3d ObjectFrame::vector_to_object(const Vec3& v) const {
  const auto& a = to_object_;
  return {a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z,
          a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
          a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z};
}

Normal3 ObjectFrame::normal_to_world(const Normal3& n_object) const {
  Normal3 n = normalize(to_world_.normal(n_object));
  return flip_normals_ ? -n : n;
}

Normal3 ObjectFrame::normal_derivative_to_world(const Normal3& n_object,
                                                const Normal3& dn_object) const {
  Normal3 dn = entropic::normal_derivative_to_world(to_world_, n_object, dn_object);
  return flip_normals_ ? -dn : dn;
}

Normal3 ObjectFrame::normal_to_object(const Normal3& n_world) const {
  // Normals map back by the transpose of the linear part.
  const auto& m = to_world_.matrix().m;
  Normal3 n(m[0][0] * n_world.x + m[1][0] * n_world.y + m[2][0] * n_world.z,
            m[0][1] * n_world.x + m[1][1] * n_world.y + m[2][1] * n_world.z,
            m[0][2] * n_world.x + m[1][2] * n_world.y + m[2][2] * n_world.z);
  n = normalize(n);
  return flip_normals_ ? -n : n;
}

float ObjectFrame::area_scale(const Normal3& n_object) const {
  if (similarity_) return uniform_scale_ * uniform_scale_;
  return abs_det_ * length(to_world_.normal(n_object));
}

Bounds3 ObjectFrame::bounds_to_world(const Bounds3& b) const {
  Bounds3 r;
  for (int i = 0; i < 8; ++i)
    r.expand(to_world_.point(Point3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                                    i & 4 ? b.max.z : b.min.z)));
  return r;
}

}  // namespace entropic
