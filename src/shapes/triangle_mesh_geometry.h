// A world-space triangle mesh as a Geometry: Embree intersects it natively, this class turns
// Embree's barycentric hits into SurfaceInteractions and samples its triangles for lights.
#pragma once

#include <memory>
#include <vector>

#include "shapes/shape.h"

namespace entropic {

class TriangleMeshGeometry final : public Geometry {
 public:
  explicit TriangleMeshGeometry(TriangleMesh world_mesh);

  size_t primitive_count() const override { return mesh_.triangle_count(); }
  Bounds3 bounds() const override { return bounds_; }
  const TriangleMesh* mesh() const override { return &mesh_; }
  SurfaceInteraction interaction(int prim, const Ray& ray, const PrimitiveHit& hit) const override;
  Normal3 hit_normal(int prim, const Ray&, const PrimitiveHit& hit) const override {
    return normals(prim, hit.u, hit.v).n;
  }
  float area(int prim) const override { return areas_[prim]; }
  ShapeSample sample(int prim, Point2 u) const override;
  // Uniform sampling of the spherical triangle the primitive subtends (Arvo 1995) when its
  // solid angle is neither tiny (area sampling is then as good and cheaper) nor close to a
  // hemisphere (where the construction loses precision); area sampling otherwise.
  std::optional<ShapeSample> sample_solid_angle(int prim, const Point3& ref, Point2 u) const override;
  float pdf_solid_angle(int prim, const Point3& ref, const SurfaceInteraction& hit) const override;
  // The triangle's box and its face normal, on the side its shading normals take.
  SurfaceBounds surface_bounds(int prim) const override;

 private:
  struct Normals {
    Normal3 n, ns;  // geometric (on the side of ns, if the mesh has normals) and shading
  };
  struct SurfacePoint {
    Point3 p;
    Normals normals;
    Point2 uv;
  };
  // The normals at barycentrics (1 - b1 - b2, b1, b2) of triangle `prim`.
  Normals normals(int prim, float b1, float b2) const;
  // Position, normals and uv there.
  SurfacePoint evaluate(int prim, float b1, float b2) const;
  // The shading derivatives at barycentrics (1 - b1 - b2, b1, b2), given the shading normal.
  SurfaceDerivatives derivatives(int prim, float b1, float b2, const Normal3& ns) const;
  // The solid angle the triangle subtends from ref, if spherical sampling applies to it.
  std::optional<float> spherical_sampling_area(int prim, const Point3& ref) const;
  const Point3& corner(int prim, int i) const { return mesh_.positions[mesh_.indices[3 * prim + i]]; }

  TriangleMesh mesh_;
  std::vector<Normal3> face_normals_;  // unit geometric normals, orientation flips applied
  std::vector<float> areas_;           // per triangle: every area-sampled light sample needs it
  Bounds3 bounds_;
};

// Transforms an object-space mesh by ctx.object_to_world (normals as normals, normalised;
// tangents as vectors) and records the orientation flags of ctx. Validates nothing.
std::shared_ptr<TriangleMeshGeometry> make_triangle_mesh_geometry(TriangleMesh object_mesh,
                                                                  const ShapeContext& ctx);

}  // namespace entropic
