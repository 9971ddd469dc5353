#include "shapes/bilinear_patch_geometry.h"

#include <cmath>

namespace entropic {

namespace {

Vec3 lerp3(float t, const Vec3& a, const Vec3& b) { return a * (1 - t) + b * t; }
Vec2 lerp2(float t, Vec2 a, Vec2 b) { return a * (1 - t) + b * t; }

// 8-point Gauss-Legendre nodes and weights on [0, 1], for patch areas.
constexpr double kGaussNodes[8] = {0.019855071751231856, 0.10166676129318664, 0.2372337950418355,
                                   0.40828267875217511, 0.59171732124782489, 0.7627662049581645,
                                   0.89833323870681336, 0.98014492824876814};
constexpr double kGaussWeights[8] = {0.050614268145188129, 0.11119051722668724,
                                     0.15685332293894364, 0.18134189168918099,
                                     0.18134189168918099, 0.15685332293894364,
                                     0.11119051722668724, 0.050614268145188129};

}  // namespace

BilinearPatchGeometry::BilinearPatchGeometry(BilinearMesh world_mesh) : mesh_(std::move(world_mesh)) {
  for (const Point3& p : mesh_.positions) bounds_.expand(p);
  areas_.resize(mesh_.patch_count());
  for (size_t prim = 0; prim < areas_.size(); ++prim) {
    double a = 0;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        a += kGaussWeights[i] * kGaussWeights[j] *
             evaluate(int(prim), float(kGaussNodes[i]), float(kGaussNodes[j])).jacobian;
    areas_[prim] = float(a);
  }
}

Bounds3 BilinearPatchGeometry::primitive_bounds(int prim) const {
  Bounds3 b;
  for (int i = 0; i < 4; ++i) b.expand(corner(prim, i));
  return b;
}

std::optional<PrimitiveHit> BilinearPatchGeometry::intersect(int prim, const Ray& ray,
                                                             float tmin) const {
  // Reshetov: the u where the ray meets the line segment between the patch's v-edges solves
  // c u^2 + b u + a = 0; then t and v follow from the ray/segment closest approach.
  Vec3 q00 = corner(prim, 0) - ray.o, q10 = corner(prim, 1) - ray.o;
  Vec3 q01 = corner(prim, 2) - ray.o, q11 = corner(prim, 3) - ray.o;
  const Vec3& d = ray.d;
  Vec3 e10 = q10 - q00, e11 = q11 - q10, e00 = q01 - q00;
  Vec3 qn = cross(e10, q01 - q11);
  float a = dot(cross(q00, d), e00);
  float c = dot(qn, d);
  float b = dot(cross(q10, d), e11) - (a + c);
  float disc = b * b - 4 * a * c;
  if (disc < 0) return std::nullopt;
  disc = std::sqrt(disc);
  float roots[2];
  if (c == 0) {  // planar (parallelogram): the equation is linear
    if (b == 0) return std::nullopt;
    roots[0] = -a / b;
    roots[1] = -1;
  } else {
    float q = -0.5f * (b + std::copysign(disc, b));
    roots[0] = q / c;
    roots[1] = a / q;
  }
  PrimitiveHit best;
  best.t = ray.tmax;
  bool found = false;
  for (float u : roots) {
    if (!(u >= 0 && u <= 1)) continue;
    Vec3 pa = lerp3(u, q00, q10), pb = lerp3(u, e00, e11);
    Vec3 n = cross(d, pb);
    float n2 = dot(n, n);
    n = cross(n, pa);
    float t = dot(n, pb), v = dot(n, d);
    if (t > tmin * n2 && t < best.t * n2 && v >= 0 && v <= n2) {
      best = PrimitiveHit{t / n2, u, v / n2};
      found = true;
    }
  }
  if (!found) return std::nullopt;
  return best;
}

BilinearPatchGeometry::SurfacePoint BilinearPatchGeometry::evaluate(int prim, float u,
                                                                    float v) const {
  const Point3 &p00 = corner(prim, 0), &p10 = corner(prim, 1), &p01 = corner(prim, 2),
               &p11 = corner(prim, 3);
  SurfacePoint s;
  s.p = lerp3(v, lerp3(u, p00, p10), lerp3(u, p01, p11));
  Vec3 dpdu = lerp3(v, p10 - p00, p11 - p01), dpdv = lerp3(u, p01 - p00, p11 - p10);
  Vec3 nc = cross(dpdu, dpdv);
  s.jacobian = length(nc);
  // pbrt-v4's orientation: cross(dp/du, dp/dv), flipped by ReverseOrientation XOR a
  // handedness swap; shading normals, if given, decide the side instead.
  s.n = s.jacobian > 0 ? nc / s.jacobian : Normal3(0, 0, 1);
  if (mesh_.reverse_orientation != mesh_.transform_swaps_handedness) s.n = -s.n;
  s.ns = s.n;
  const int* vi = &mesh_.indices[4 * prim];
  if (!mesh_.normals.empty()) {
    const auto& N = mesh_.normals;
    Normal3 ns = lerp3(v, lerp3(u, N[vi[0]], N[vi[1]]), lerp3(u, N[vi[2]], N[vi[3]]));
    if (length_squared(ns) > 0) {
      s.ns = normalize(ns);
      if (mesh_.reverse_orientation) s.ns = -s.ns;
      s.n = face_forward(s.n, s.ns);
    }
  }
  s.uv = Point2(u, v);
  if (!mesh_.uvs.empty()) {
    const auto& T = mesh_.uvs;
    s.uv = lerp2(v, lerp2(u, T[vi[0]], T[vi[1]]), lerp2(u, T[vi[2]], T[vi[3]]));
  }
  return s;
}

SurfaceDerivatives BilinearPatchGeometry::derivatives(int prim, float u, float v,
                                                     const SurfacePoint& s) const {
  const Point3 &p00 = corner(prim, 0), &p10 = corner(prim, 1), &p01 = corner(prim, 2),
               &p11 = corner(prim, 3);
  SurfaceDerivatives d;
  d.dpdu = lerp3(v, p10 - p00, p11 - p01);
  d.dpdv = lerp3(u, p01 - p00, p11 - p10);
  // The normal's derivatives by the Weingarten equations: a bilinear patch has d2p/du2 =
  // d2p/dv2 = 0, so only the mixed second derivative bends it.
  Vec3 d2pduv = (p00 - p01) + (p11 - p10);
  Normal3 nc = cross(d.dpdu, d.dpdv);
  if (length_squared(nc) > 0) {
    Normal3 n = normalize(nc);
    float E = dot(d.dpdu, d.dpdu), F = dot(d.dpdu, d.dpdv), G = dot(d.dpdv, d.dpdv);
    float f = dot(n, d2pduv), egf2 = E * G - F * F;
    float inv = egf2 > 0 ? 1 / egf2 : 0;
    d.dndu = (d.dpdu * (f * F) - d.dpdv * (f * E)) * inv;
    d.dndv = (d.dpdv * (f * F) - d.dpdu * (f * G)) * inv;
    if (dot(n, s.n) < 0) {  // the orientation flips of evaluate()
      d.dndu = -d.dndu;
      d.dndv = -d.dndv;
    }
  }
  const int* vi = &mesh_.indices[4 * prim];
  bool shading_normals = !mesh_.normals.empty();
  if (shading_normals) {
    const auto& N = mesh_.normals;
    float sign = mesh_.reverse_orientation ? -1 : 1;  // as evaluate() flips the shading normal
    d.dndu = lerp3(v, N[vi[1]] - N[vi[0]], N[vi[3]] - N[vi[2]]) * sign;
    d.dndv = lerp3(u, N[vi[2]] - N[vi[0]], N[vi[3]] - N[vi[1]]) * sign;
  }
  if (!mesh_.uvs.empty()) {
    // Derivatives in (s, t) by the chain rule through the (u, v) -> (s, t) map.
    const auto& T = mesh_.uvs;
    Vec2 dstdu = lerp2(v, T[vi[1]] - T[vi[0]], T[vi[3]] - T[vi[2]]);
    Vec2 dstdv = lerp2(u, T[vi[2]] - T[vi[0]], T[vi[3]] - T[vi[1]]);
    float det = dstdu.x * dstdv.y - dstdu.y * dstdv.x;
    if (std::abs(det) > 1e-9f) {
      auto to_st = [&](Vec3* du, Vec3* dv) {
        Vec3 ds = (*du * dstdv.y - *dv * dstdu.y) / det;
        Vec3 dt = (*dv * dstdu.x - *du * dstdv.x) / det;
        *du = ds;
        *dv = dt;
      };
      to_st(&d.dpdu, &d.dpdv);
      to_st(&d.dndu, &d.dndv);
    }
  }
  if (shading_normals) orthogonal_shading_tangents(s.ns, &d.dpdu, &d.dpdv);
  return d;
}

SurfaceInteraction BilinearPatchGeometry::interaction(int prim, const Ray& ray,
                                                      const PrimitiveHit& hit) const {
  SurfacePoint s = evaluate(prim, hit.u, hit.v);
  return surface_interaction(ray, hit.t, s.p, s.n, s.ns, derivatives(prim, hit.u, hit.v, s),
                             s.uv);
}

ShapeSample BilinearPatchGeometry::sample(int prim, Point2 u) const {
  SurfacePoint s = evaluate(prim, u.x, u.y);
  return ShapeSample{s.p, s.n, s.uv, s.jacobian > 0 ? 1 / s.jacobian : 0};
}

Point2 BilinearPatchGeometry::invert(int prim, const Point3& p) const {
  const Point3 &p00 = corner(prim, 0), &p10 = corner(prim, 1), &p01 = corner(prim, 2),
               &p11 = corner(prim, 3);
  float u = 0.5f, v = 0.5f;
  for (int iteration = 0; iteration < 10; ++iteration) {
    Vec3 r = p - lerp3(v, lerp3(u, p00, p10), lerp3(u, p01, p11));
    Vec3 pu = lerp3(v, p10 - p00, p11 - p01), pv = lerp3(u, p01 - p00, p11 - p10);
    // Normal equations of the 3x2 least-squares step.
    float a = dot(pu, pu), b = dot(pu, pv), c = dot(pv, pv);
    float det = a * c - b * b;
    if (!(det > 0)) break;
    float ru = dot(pu, r), rv = dot(pv, r);
    float du = (c * ru - b * rv) / det, dv = (a * rv - b * ru) / det;
    u = std::clamp(u + du, 0.0f, 1.0f);
    v = std::clamp(v + dv, 0.0f, 1.0f);
    if (std::abs(du) + std::abs(dv) < 1e-6f) break;
  }
  return Point2(u, v);
}

float BilinearPatchGeometry::pdf_area(int prim, const SurfaceInteraction& hit) const {
  Point2 uv = invert(prim, hit.p);
  float jacobian = evaluate(prim, uv.x, uv.y).jacobian;
  return jacobian > 0 ? 1 / jacobian : 0;
}

std::shared_ptr<BilinearPatchGeometry> make_bilinear_patch_geometry(BilinearMesh mesh,
                                                                    const ShapeContext& ctx) {
  const Transform& t = ctx.object_to_world;
  if (!t.is_identity()) transform_vertices(t, &mesh.positions, &mesh.normals);
  mesh.reverse_orientation = ctx.reverse_orientation;
  mesh.transform_swaps_handedness = t.swaps_handedness();
  return std::make_shared<BilinearPatchGeometry>(std::move(mesh));
}

}  // namespace entropic
