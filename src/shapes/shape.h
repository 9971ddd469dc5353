// Geometry: what a Shape plugin produces. A Geometry is a set of primitives (triangles of one
// mesh, or one analytic surface) that the Embree scene intersects, and that area lights sample.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/interaction.h"
#include "core/direction_cone.h"
#include "core/math.h"
#include "core/registry.h"
#include "core/transform.h"

namespace entropic {

// A point sampled on a surface. `pdf` is per unit area for Geometry::sample, per unit solid
// angle for Geometry::sample_solid_angle.
struct ShapeSample {
  Point3 p;
  Normal3 n;  // unit, on the outside (after ReverseOrientation)
  Point2 uv;
  float pdf = 0;
};

// A world-space triangle mesh: what Embree intersects for trianglemesh, plymesh, loopsubdiv
// and tessellated shapes. Normals and uvs are optional (empty or one per vertex).
struct TriangleMesh {
  std::vector<Point3> positions;
  std::vector<Normal3> normals;
  std::vector<Point2> uvs;
  std::vector<Vec3> tangents;  // optional shading tangents (pbrt's "S"), one per vertex
  std::vector<int> indices;  // 3 per triangle
  bool reverse_orientation = false;  // flips geometric and shading normals
  // The object-to-world transform mirrored the mesh; like pbrt-v4, this flips the geometric
  // normal (the shading normals were transformed as normals and need no flip).
  bool transform_swaps_handedness = false;
  size_t triangle_count() const { return indices.size() / 3; }
};

// World-space cubic Bézier curve segments: what Embree intersects natively for the curve
// shape. Four control points per segment, each with the curve's radius there (Embree
// interpolates it with the same basis); ribbons also have a normal per control point.
struct CurveVertex {
  Point3 p;
  float radius;
};
struct CurveSegments {
  enum class Type { Flat, Ribbon, Cylinder };
  Type type = Type::Flat;
  std::vector<CurveVertex> vertices;  // 4 per segment
  std::vector<Normal3> normals;       // ribbons: 4 per segment
  std::vector<unsigned> first_vertex;  // per segment: 4 * index, Embree's index buffer
  std::vector<Point2> u_range;         // per segment: pbrt-v4's curve parameter at its ends
  bool reverse_orientation = false;
  size_t segment_count() const { return first_vertex.size(); }
};

// The hit parameters Embree reports: for triangles (u, v) are barycentrics of vertices 1 and
// 2; for analytic geometry they are whatever its intersect() wrote.
struct PrimitiveHit {
  float t = kInfinity;
  float u = 0, v = 0;
};

// Where a primitive's surface is and which way it faces (for the BVH light sampler).
struct SurfaceBounds {
  Bounds3 box;
  DirectionCone normals;  // holds the normal of every point (the one emission's side follows)
};

class Geometry {
 public:
  virtual ~Geometry() = default;
  virtual size_t primitive_count() const = 0;
  virtual Bounds3 bounds() const = 0;  // world space (object space inside ObjectBegin)

  // Triangle geometry returns its mesh and Embree intersects it natively; analytic geometry
  // returns null (here and from curves()) and implements intersect() (called by Embree's
  // user-geometry callback).
  virtual const TriangleMesh* mesh() const { return nullptr; }
  // A moving mesh returns its poses at equally spaced times from the transforms' start to
  // their end (the first is mesh()): Embree interpolates between them by the ray's time.
  // Empty for geometry that does not move.
  virtual std::vector<const TriangleMesh*> motion_steps() const { return {}; }
  // Curve geometry returns its segments and Embree intersects them natively too.
  virtual const CurveSegments* curves() const { return nullptr; }
  virtual std::optional<PrimitiveHit> intersect(int prim, const Ray& ray, float tmin) const;
  virtual Bounds3 primitive_bounds(int prim) const;

  // The full hit record from Embree's (prim, u, v, t); material and light are set by the caller.
  virtual SurfaceInteraction interaction(int prim, const Ray& ray, const PrimitiveHit& hit) const = 0;
  // interaction(...).n alone, for culling the backs of one-sided geometry. The default
  // computes the whole interaction.
  virtual Normal3 hit_normal(int prim, const Ray& ray, const PrimitiveHit& hit) const;

  // Area measure and uniform-by-area sampling of one primitive (for area lights).
  virtual float area(int prim) const = 0;
  float total_area() const;  // of every primitive
  virtual ShapeSample sample(int prim, Point2 u) const = 0;
  // The per-area density of sample() at `hit`; 1 / area unless sampling is not uniform.
  virtual float pdf_area(int prim, const SurfaceInteraction& hit) const;
  // Sampling as seen from `ref`, pdf per solid angle. The default converts area sampling.
  virtual std::optional<ShapeSample> sample_solid_angle(int prim, const Point3& ref, Point2 u) const;
  // The solid-angle pdf of sample_solid_angle for the direction that reached `hit`.
  virtual float pdf_solid_angle(int prim, const Point3& ref, const SurfaceInteraction& hit) const;
  // The default bounds the whole geometry, facing every way.
  virtual SurfaceBounds surface_bounds(int prim) const;
};

// The shading geometry's partial derivatives at a surface point (SurfaceInteraction's
// dpdu, dpdv, dndu, dndv).
struct SurfaceDerivatives {
  Vec3 dpdu, dpdv;
  Normal3 dndu, dndv;
};

// The hit record Geometry::interaction returns for `ray` reaching a surface point at ray
// parameter t. A dpdu that is zero or parallel to n (degenerate uvs, a pole of the
// parameterisation) is replaced, with dpdv, by tangents of n: shading frames are built from
// it; a dpdv alone that is degenerate becomes n x dpdu (pbrt-v4's orientation, n along
// dpdu x dpdv).
SurfaceInteraction surface_interaction(const Ray& ray, float t, const Point3& p, const Normal3& n,
                                       const Normal3& ns, const SurfaceDerivatives& d, Point2 uv);

// pbrt-v4's shading tangents for a shading normal that differs from the geometric one:
// `dpdu` made orthogonal to ns (any tangent of ns if it is parallel) and dpdv = ns x dpdu.
void orthogonal_shading_tangents(const Normal3& ns, Vec3* dpdu, Vec3* dpdv);

// The derivative of a unit normal after a transform, given the object-space unit normal n and
// its derivative dn: normals map by the inverse transpose and are renormalised, so the world
// derivative is the part of the mapped dn across the world normal, over the mapped length.
Normal3 normal_derivative_to_world(const Transform& to_world, const Normal3& n, const Normal3& dn);

// A mesh's object-space vertices taken to world space: positions as points, normals as normals,
// renormalised (zero normals stay zero).
void transform_vertices(const Transform& object_to_world, std::vector<Point3>* positions,
                        std::vector<Normal3>* normals);

// What the scene builder passes to a shape plugin.
struct ShapeContext {
  Transform object_to_world;
  bool reverse_orientation = false;
  std::string search_directory;  // relative file names resolve against the main scene's folder
  FileLoc loc;                   // the Shape directive
};

using ShapeRegistry = Registry<std::vector<std::shared_ptr<Geometry>>, ShapeContext>;
// Every shape also takes pbrt-v4's "alpha" and "bool onesided" (entropic's extension:
// invisible to rays that arrive at the back of its geometric normal, as MGF's `sides 1` asks).
// The scene builder reads both; shape plugins ignore them.
ShapeRegistry& shape_registry();
bool shape_is_one_sided(const ParamDict& params);

}  // namespace entropic
