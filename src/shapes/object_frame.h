// Where an analytic surface sits in the world: its object-to-world transform with what
// intersection, shading and sampling need from it.
#pragma once

#include "core/transform.h"
#include "shapes/shape.h"
#include "shapes/vec3d.h"

namespace entropic {

class ObjectFrame {
 public:
  explicit ObjectFrame(const ShapeContext& ctx);

  // Rays into object space, in double precision; the direction is not renormalised, so the
  // ray parameter t is the same in both spaces.
  Vec3d point_to_object(const Point3& p) const;
  Vec3d vector_to_object(const Vec3& v) const;

  Point3 point_to_world(const Point3& p) const { return to_world_.point(p); }
  Vec3 vector_to_world(const Vec3& v) const { return to_world_.vector(v); }
  // The unit world normal of an outward object-space normal, flipped as pbrt-v4 flips
  // quadric normals: by ReverseOrientation XOR a handedness-swapping transform.
  Normal3 normal_to_world(const Normal3& n_object) const;
  // The derivative of normal_to_world(n_object) given the derivative of n_object (flipped
  // with it).
  Normal3 normal_derivative_to_world(const Normal3& n_object, const Normal3& dn_object) const;
  // The outward unit object-space normal of a world normal from normal_to_world().
  Normal3 normal_to_object(const Normal3& n_world) const;

  // World area per object area at a point with unit object normal n (Nanson's formula,
  // |det M| |M^-T n|); constant when the transform is a similarity.
  float area_scale(const Normal3& n_object) const;
  // True if the transform preserves shape (rotation, uniform scale, translation, mirroring).
  bool is_similarity() const { return similarity_; }
  // The scale factor of a similarity transform.
  float uniform_scale() const { return uniform_scale_; }
  Bounds3 bounds_to_world(const Bounds3& object_bounds) const;

 private:
  Transform to_world_;
  double to_object_[3][4];  // the inverse's affine rows, in double precision
  bool flip_normals_;
  bool similarity_;
  float uniform_scale_;
  float abs_det_;
};

}  // namespace entropic
