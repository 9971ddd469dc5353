#include "media/box_medium.h"

namespace entropic {

BoxMedium::BoxMedium(float g, const Transform& medium_to_world, const Point3& p0,
                     const Point3& p1, MajorantGrid majorants)
    : Medium(g),
      world_to_medium_(medium_to_world.inverse()),
      p0_(p0),
      extent_(p1 - p0),
      grid_(std::move(majorants)) {}

Point3 BoxMedium::point_to_box(const Point3& p_world) const {
  Vec3 q = world_to_medium_.point(p_world) - p0_;
  return Point3(q.x / extent_.x, q.y / extent_.y, q.z / extent_.z);
}

Vec3 BoxMedium::vector_to_box(const Vec3& v_world) const {
  Vec3 q = world_to_medium_.vector(v_world);
  return Vec3(q.x / extent_.x, q.y / extent_.y, q.z / extent_.z);
}

MediumProperties BoxMedium::at(const Point3& p) const {
  Point3 u = point_to_box(p);
  for (int a = 0; a < 3; ++a)
    if (!(u[a] >= 0 && u[a] <= 1)) return MediumProperties{};
  return at_box(u);
}

void BoxMedium::majorants(const Ray& ray, float tmax, const MajorantVisitor& visit) const {
  // The box is the unit cube in box coordinates, where the ray keeps its parameter t.
  Point3 o = point_to_box(ray.o);
  Vec3 d = vector_to_box(ray.d);
  float t0 = 0, t1 = tmax;
  for (int a = 0; a < 3; ++a) {
    float inv = 1 / d[a];
    float near = (0 - o[a]) * inv, far = (1 - o[a]) * inv;
    if (near > far) std::swap(near, far);
    t0 = near > t0 ? near : t0;  // NaN (a ray in the box's plane) leaves the range alone
    t1 = far < t1 ? far : t1;
    if (t0 > t1) return;
  }
  grid_.traverse(o, d, t0, t1, [&](float ta, float tb, const RGB& sigma_maj) {
    return visit(MajorantSegment{ta, tb, sigma_maj});
  });
}

void read_box(const ParamDict& params, Point3* p0, Point3* p1) {
  *p0 = params.get_point3("p0", Point3(0, 0, 0));
  *p1 = params.get_point3("p1", Point3(1, 1, 1));
  for (int a = 0; a < 3; ++a)
    if (!((*p1)[a] > (*p0)[a]))
      throw_error(params.find("p1") ? params.find("p1")->loc : params.loc(),
                  "the medium's box is empty: p1 must exceed p0 on every axis");
}

}  // namespace entropic
