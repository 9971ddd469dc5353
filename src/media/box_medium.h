// A medium confined to a box [p0, p1] of its own space (the CTM at MakeNamedMedium): the
// common part of pbrt-v4's grid media and its cloud. Rays are clipped to the box and cut into
// segments by a majorant grid over it; subclasses give the coefficients at box coordinates.
#pragma once

#include <optional>

#include "media/majorant_grid.h"
#include "media/medium.h"

namespace entropic {

class BoxMedium : public Medium {
 public:
  BoxMedium(float g, const Transform& medium_to_world, const Point3& p0, const Point3& p1,
            MajorantGrid majorants);

  MediumProperties at(const Point3& p) const final;
  void majorants(const Ray& ray, float tmax, const MajorantVisitor& visit) const final;
  const MajorantGrid& majorant_grid() const { return grid_; }

 protected:
  // The coefficients at `u`, the point's coordinates in the box scaled to the unit cube.
  virtual MediumProperties at_box(const Point3& u) const = 0;

 private:
  Point3 point_to_box(const Point3& p_world) const;
  Vec3 vector_to_box(const Vec3& v_world) const;

  Transform world_to_medium_;
  Point3 p0_;
  Vec3 extent_;
  MajorantGrid grid_;
};

// Reads "p0" and "p1" (pbrt-v4's defaults: the unit cube); throws at the parameter if the box
// is empty.
void read_box(const ParamDict& params, Point3* p0, Point3* p1);

}  // namespace entropic
