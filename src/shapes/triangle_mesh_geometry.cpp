#include "shapes/triangle_mesh_geometry.h"

#include "core/sampling.h"
#include "shapes/spherical_triangle.h"

namespace entropic {

namespace {

// Arvo's spherical sampling only pays where the solid angle density of area sampling varies
// strongly over the triangle, i.e. close to it; elsewhere area sampling is about as good and
// several times cheaper (no atan2, no sincos). The choice uses a trig-free estimate of the
// subtended solid angle, area * |cos| / d^2 from the centroid, so that sample and pdf agree.
constexpr float kMinSphericalSamplingEstimate = 0.1f;
// Beyond this (steradians) Arvo's method loses precision: nearly the whole hemisphere.
constexpr float kMaxSphericalSamplingArea = 6.0f;

// pbrt-v4's default parameterisation of a triangle without uvs.
constexpr Point2 kDefaultUV[3] = {{0, 0}, {1, 0}, {1, 1}};

}  // namespace

TriangleMeshGeometry::TriangleMeshGeometry(TriangleMesh world_mesh) : mesh_(std::move(world_mesh)) {
  for (const Point3& p : mesh_.positions) bounds_.expand(p);
  // pbrt-v4's convention: the winding gives the geometric normal, flipped by
  // ReverseOrientation XOR a handedness-swapping transform. Computed once: every hit and every
  // light sample needs it.
  bool flip = mesh_.reverse_orientation != mesh_.transform_swaps_handedness;
  face_normals_.resize(mesh_.triangle_count());
  for (size_t t = 0; t < face_normals_.size(); ++t) {
    Vec3 n = cross(corner(int(t), 0) - corner(int(t), 2), corner(int(t), 1) - corner(int(t), 2));
    float len = length(n);
    face_normals_[t] = len > 0 ? n * ((flip ? -1 : 1) / len) : Normal3(0, 0, 0);
  }
  areas_.resize(mesh_.triangle_count());
  for (size_t t = 0; t < areas_.size(); ++t) {
    const int i = int(t);
    areas_[t] = 0.5f * length(cross(corner(i, 1) - corner(i, 0), corner(i, 2) - corner(i, 0)));
  }
}

TriangleMeshGeometry::Normals TriangleMeshGeometry::normals(int prim, float b1, float b2) const {
  Normals s{face_normals_[prim], face_normals_[prim]};
  // Shading normals, where given, decide the side of the geometric normal.
  if (!mesh_.normals.empty()) {
    const int* v = &mesh_.indices[3 * prim];
    Normal3 ns = mesh_.normals[v[0]] * (1 - b1 - b2) + mesh_.normals[v[1]] * b1 +
                 mesh_.normals[v[2]] * b2;
    if (length_squared(ns) > 0) {
      s.ns = normalize(ns);
      if (mesh_.reverse_orientation) s.ns = -s.ns;
      s.n = face_forward(s.n, s.ns);
    }
  }
  return s;
}

SurfaceBounds TriangleMeshGeometry::surface_bounds(int prim) const {
  SurfaceBounds b{{}, DirectionCone::everywhere()};
  for (int i = 0; i < 3; ++i) b.box.expand(corner(prim, i));
  Normal3 n = face_normals_[prim];
  if (n == Normal3(0, 0, 0)) return b;
  // normals() turns n to the side of the interpolated shading normal: when every vertex
  // normal lies on one side, so does every interpolation of them; otherwise both sides occur.
  if (!mesh_.normals.empty()) {
    int positive = 0, negative = 0;
    for (int i = 0; i < 3; ++i) {
      float side = dot(n, mesh_.normals[mesh_.indices[3 * prim + i]]);
      if (mesh_.reverse_orientation) side = -side;
      positive += side > 0;
      negative += side < 0;
    }
    if (negative == 3) n = -n;
    else if (positive != 3) return b;
  }
  b.normals = {n, 1};
  return b;
}

TriangleMeshGeometry::SurfacePoint TriangleMeshGeometry::evaluate(int prim, float b1,
                                                                  float b2) const {
  const int* v = &mesh_.indices[3 * prim];
  float b0 = 1 - b1 - b2;
  const Point3 &p0 = mesh_.positions[v[0]], &p1 = mesh_.positions[v[1]],
               &p2 = mesh_.positions[v[2]];
  SurfacePoint s;
  s.p = p0 * b0 + p1 * b1 + p2 * b2;
  s.normals = normals(prim, b1, b2);
  if (mesh_.uvs.empty())
    s.uv = kDefaultUV[0] * b0 + kDefaultUV[1] * b1 + kDefaultUV[2] * b2;
  else
    s.uv = mesh_.uvs[v[0]] * b0 + mesh_.uvs[v[1]] * b1 + mesh_.uvs[v[2]] * b2;
  return s;
}

SurfaceDerivatives TriangleMeshGeometry::derivatives(int prim, float b1, float b2,
                                                    const Normal3& ns) const {
  const int* v = &mesh_.indices[3 * prim];
  // [dp02 dp12] = [dpdu dpdv] [duv02 duv12], solved for the uv parameterisation's tangents,
  // and the same for the per-vertex normals' dndu, dndv.
  Point2 uv[3];
  for (int i = 0; i < 3; ++i) uv[i] = mesh_.uvs.empty() ? kDefaultUV[i] : mesh_.uvs[v[i]];
  Vec2 duv02 = uv[0] - uv[2], duv12 = uv[1] - uv[2];
  Vec3 dp02 = corner(prim, 0) - corner(prim, 2), dp12 = corner(prim, 1) - corner(prim, 2);
  float det = duv02.x * duv12.y - duv02.y * duv12.x;
  bool degenerate_uv = !(std::abs(det) > 1e-9f);
  SurfaceDerivatives d;
  if (!degenerate_uv) {
    d.dpdu = (dp02 * duv12.y - dp12 * duv02.y) / det;
    d.dpdv = (dp12 * duv02.x - dp02 * duv12.x) / det;
  }
  if (mesh_.normals.empty() && mesh_.tangents.empty()) return d;  // shading = geometry

  // pbrt-v4's shading tangents: dpdu (or the mesh's tangents) made orthogonal to the shading
  // normal, and dpdv = ns x dpdu.
  Vec3 ss = d.dpdu;
  if (!mesh_.tangents.empty())
    ss = mesh_.tangents[v[0]] * (1 - b1 - b2) + mesh_.tangents[v[1]] * b1 +
         mesh_.tangents[v[2]] * b2;
  d.dpdu = ss;
  orthogonal_shading_tangents(ns, &d.dpdu, &d.dpdv);
  if (!mesh_.normals.empty() && !degenerate_uv) {
    Normal3 dn02 = mesh_.normals[v[0]] - mesh_.normals[v[2]];
    Normal3 dn12 = mesh_.normals[v[1]] - mesh_.normals[v[2]];
    float sign = mesh_.reverse_orientation ? -1 : 1;  // as the shading normal is flipped
    d.dndu = (dn02 * duv12.y - dn12 * duv02.y) * (sign / det);
    d.dndv = (dn12 * duv02.x - dn02 * duv12.x) * (sign / det);
  }
  return d;
}

SurfaceInteraction TriangleMeshGeometry::interaction(int prim, const Ray& ray,
                                                     const PrimitiveHit& hit) const {
  SurfacePoint s = evaluate(prim, hit.u, hit.v);
  return surface_interaction(ray, hit.t, s.p, s.normals.n, s.normals.ns,
                             derivatives(prim, hit.u, hit.v, s.normals.ns), s.uv);
}

ShapeSample TriangleMeshGeometry::sample(int prim, Point2 u) const {
  auto b = sample_uniform_triangle(u);
  SurfacePoint s = evaluate(prim, b[1], b[2]);
  return ShapeSample{s.p, s.normals.n, s.uv, 1 / area(prim)};
}

std::optional<float> TriangleMeshGeometry::spherical_sampling_area(int prim,
                                                                   const Point3& ref) const {
  Vec3 a = corner(prim, 0) - ref, b = corner(prim, 1) - ref, c = corner(prim, 2) - ref;
  Vec3 to_centroid = (a + b + c) / 3;
  float d2 = length_squared(to_centroid);
  Vec3 twice_area_normal = cross(b - a, c - a);
  float estimate = 0.5f * std::abs(dot(twice_area_normal, to_centroid)) / (d2 * std::sqrt(d2));
  if (!(estimate >= kMinSphericalSamplingEstimate)) return std::nullopt;
  if (length_squared(a) == 0 || length_squared(b) == 0 || length_squared(c) == 0)
    return std::nullopt;
  float omega = spherical_triangle_area(normalize(a), normalize(b), normalize(c));
  if (!(omega > 0 && omega <= kMaxSphericalSamplingArea)) return std::nullopt;
  return omega;
}

std::optional<ShapeSample> TriangleMeshGeometry::sample_solid_angle(int prim, const Point3& ref,
                                                                    Point2 u) const {
  std::optional<float> omega = spherical_sampling_area(prim, ref);
  if (!omega) return Geometry::sample_solid_angle(prim, ref, u);
  const Point3 &p0 = corner(prim, 0), &p1 = corner(prim, 1), &p2 = corner(prim, 2);
  Vec3 w = sample_spherical_triangle(normalize(p0 - ref), normalize(p1 - ref),
                                     normalize(p2 - ref), *omega, u);
  // Where the sampled direction meets the triangle's plane, as barycentrics.
  Vec3 ng = cross(p1 - p0, p2 - p0);
  float denom = dot(w, ng);
  if (denom == 0) return std::nullopt;
  float t = dot(p0 - ref, ng) / denom;
  if (!(t > 0)) return std::nullopt;
  Point3 p = ref + w * t;
  float inv_area2 = 1 / length_squared(ng);
  float b1 = std::clamp(dot(cross(p0 - p2, p - p2), ng) * inv_area2, 0.0f, 1.0f);
  float b2 = std::clamp(dot(cross(p1 - p0, p - p0), ng) * inv_area2, 0.0f, 1.0f - b1);
  SurfacePoint s = evaluate(prim, b1, b2);
  return ShapeSample{s.p, s.normals.n, s.uv, 1 / *omega};
}

float TriangleMeshGeometry::pdf_solid_angle(int prim, const Point3& ref,
                                            const SurfaceInteraction& hit) const {
  std::optional<float> omega = spherical_sampling_area(prim, ref);
  if (!omega) return Geometry::pdf_solid_angle(prim, ref, hit);
  return 1 / *omega;
}

std::shared_ptr<TriangleMeshGeometry> make_triangle_mesh_geometry(TriangleMesh mesh,
                                                                  const ShapeContext& ctx) {
  const Transform& t = ctx.object_to_world;
  if (!t.is_identity()) {
    transform_vertices(t, &mesh.positions, &mesh.normals);
    for (Vec3& s : mesh.tangents) s = t.vector(s);
  }
  mesh.reverse_orientation = ctx.reverse_orientation;
  mesh.transform_swaps_handedness = t.swaps_handedness();
  return std::make_shared<TriangleMeshGeometry>(std::move(mesh));
}

}  // namespace entropic
