// A world-space mesh of bilinear patches (pbrt-v4's "bilinearmesh"), intersected exactly
// with Reshetov's ray/patch algorithm (Ray Tracing Gems, 2019, ch. 8 "Cool Patches") through
// Embree's user-geometry callback, so curved patches render as curved.
#pragma once

#include <memory>
#include <vector>

#include "shapes/shape.h"

namespace entropic {

struct BilinearMesh {
  std::vector<Point3> positions;
  std::vector<Normal3> normals;  // optional, one per vertex
  std::vector<Point2> uvs;       // optional, one per vertex
  std::vector<int> indices;      // 4 per patch: p00 p10 p01 p11
  bool reverse_orientation = false;
  bool transform_swaps_handedness = false;
  size_t patch_count() const { return indices.size() / 4; }
};

class BilinearPatchGeometry final : public Geometry {
 public:
  explicit BilinearPatchGeometry(BilinearMesh world_mesh);

  size_t primitive_count() const override { return mesh_.patch_count(); }
  Bounds3 bounds() const override { return bounds_; }
  Bounds3 primitive_bounds(int prim) const override;  // the corners' box contains the patch
  SurfaceBounds surface_bounds(int prim) const override {
    return {primitive_bounds(prim), DirectionCone::everywhere()};
  }
  std::optional<PrimitiveHit> intersect(int prim, const Ray& ray, float tmin) const override;
  // hit.u and hit.v are the patch parameters (u from p00 to p10, v from p00 to p01).
  SurfaceInteraction interaction(int prim, const Ray& ray, const PrimitiveHit& hit) const override;
  float area(int prim) const override { return areas_[prim]; }
  // Uniform in (u, v): the per-area density is 1 / |dp/du x dp/dv|, exactly 1 / area for
  // parallelograms.
  ShapeSample sample(int prim, Point2 u) const override;
  float pdf_area(int prim, const SurfaceInteraction& hit) const override;

 private:
  struct SurfacePoint {
    Point3 p;
    Normal3 n, ns;
    Point2 uv;
    float jacobian;  // |dp/du x dp/dv| in patch parameters
  };
  SurfacePoint evaluate(int prim, float u, float v) const;
  // The shading derivatives at (u, v), in uv coordinates if the mesh has them.
  SurfaceDerivatives derivatives(int prim, float u, float v, const SurfacePoint& s) const;
  // The patch parameters of a point on the patch (Gauss-Newton on the position).
  Point2 invert(int prim, const Point3& p) const;
  const Point3& corner(int prim, int i) const { return mesh_.positions[mesh_.indices[4 * prim + i]]; }

  BilinearMesh mesh_;
  std::vector<float> areas_;
  Bounds3 bounds_;
};

std::shared_ptr<BilinearPatchGeometry> make_bilinear_patch_geometry(BilinearMesh object_mesh,
                                                                    const ShapeContext& ctx);

}  // namespace entropic
