#include "radiosity/patches.h"

#include <algorithm>
#include <set>

#include "core/error.h"
#include "core/sampling.h"
#include "core/scratch.h"
#include "lights/light.h"
#include "materials/albedo.h"
#include "materials/material.h"
#include "scene/scene.h"
#include "shapes/triangle_mesh_geometry.h"

namespace entropic {

float triangle_area(const Point3& a, const Point3& b, const Point3& c) {
  return 0.5f * length(cross(b - a, c - a));
}

namespace {

float polygon_area(const std::array<Point3, 4>& v, int count) {
  float area = triangle_area(v[0], v[1], v[2]);
  return count == 4 ? area + triangle_area(v[0], v[2], v[3]) : area;
}

Normal3 polygon_normal(const std::array<Point3, 4>& v, int count) {
  Vec3 n = cross(v[1] - v[0], v[2] - v[0]);
  if (count == 4) n += cross(v[2] - v[0], v[3] - v[0]);
  float len = length(n);
  return len > 0 ? n / len : Normal3(0, 0, 1);
}

// A quad whose corners lie in one plane, turning the same way at every corner.
bool is_planar_convex(const std::array<Point3, 4>& v, float scale) {
  Normal3 n = polygon_normal(v, 4);
  for (int i = 0; i < 4; ++i) {
    if (std::abs(dot(v[i] - v[0], n)) > 1e-4f * scale) return false;
    Vec3 turn = cross(v[(i + 1) % 4] - v[i], v[(i + 2) % 4] - v[(i + 1) % 4]);
    if (!(dot(turn, n) > 0)) return false;
  }
  return true;
}

// The primitive's sampling domain corners as a quad, if the primitive is that planar convex
// quad under its bilinear map (a flat parallelogram-like bilinear patch): then it is one patch
// rather than a grid. Edge midpoints and the centre must sit where the bilinear map puts them.
std::optional<std::array<Point3, 4>> flat_bilinear_quad(const Geometry& g, int prim,
                                                        const Transform& T, float scale) {
  auto at = [&](float u, float v) { return T.point(g.sample(prim, {u, v}).p); };
  std::array<Point3, 4> q{at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
  if (!is_planar_convex(q, scale)) return std::nullopt;
  auto near = [&](const Point3& a, const Point3& b) { return distance(a, b) <= 1e-5f * scale; };
  if (!near(at(0.5f, 0), (q[0] + q[1]) * 0.5f) || !near(at(1, 0.5f), (q[1] + q[2]) * 0.5f) ||
      !near(at(0.5f, 1), (q[3] + q[2]) * 0.5f) || !near(at(0, 0.5f), (q[0] + q[3]) * 0.5f) ||
      !near(at(0.5f, 0.5f), (q[0] + q[1] + q[2] + q[3]) * 0.25f))
    return std::nullopt;
  return q;
}

}  // namespace

// What a point of a shape reflects and emits, as radiosity models it.
struct SurfaceResponse {
  RGB rho_front, rho_back, e_front, e_back;
};

// Collects the reflectance and emission of a polygon from points of its source primitive,
// and warns once per material about what radiosity approximates.
class ResponseReader {
 public:
  explicit ResponseReader(bool warn) : warn_(warn) {}

  // Whether radiosity can mesh the material (it has a BSDF: not "interface").
  static bool meshable(const Material* material) { return material && material->has_bsdf(); }

  // The average response over surface points `si` (with their area lights).
  SurfaceResponse average(const Primitive& primitive, const std::vector<SurfaceInteraction>& points,
                          const Light* light) {
    SurfaceResponse r{RGB(0), RGB(0), RGB(0), RGB(0)};
    std::vector<RGB> front;
    for (const SurfaceInteraction& si : points) {
      RGB rho = hemispherical_albedo(*primitive.material, si, si.n, scratch_);
      front.push_back(rho);
      r.rho_front += rho;
      r.rho_back += hemispherical_albedo(*primitive.material, si, -si.n, scratch_);
      if (light) {
        r.e_front += light->L(si.p, si.n, si.uv, si.n) * kPi;
        r.e_back += light->L(si.p, si.n, si.uv, -si.n) * kPi;
      }
    }
    float inv = 1.0f / float(points.size());
    r.rho_front *= inv;
    r.rho_back *= inv;
    r.e_front *= inv;
    r.e_back *= inv;
    if (warn_) check_material(primitive, points.front(), front);
    return r;
  }

 private:
  void check_material(const Primitive& primitive, const SurfaceInteraction& si,
                      const std::vector<RGB>& samples) {
    const Material* m = primitive.material;
    if (!lambertian_reflectance(*m, si, si.n, scratch_)) {
      if (!warned_.insert(m).second) return;
      scratch_.reset();
      unsigned flags = m->bsdf(si, 0.5f, scratch_).flags();
      RGB a = samples.front();
      warn(primitive.loc,
           "radiosity: this shape's material is not Lambertian (its lobes: {}); its "
           "hemispherical albedo at normal incidence, ({:.3g}, {:.3g}, {:.3g}), is used as its "
           "diffuse reflectance",
           describe(flags), a.r, a.g, a.b);
      return;
    }
    // Exact for Lambertian materials (but for rounding), so a difference between points is
    // the texture's.
    auto differs = [](const RGB& a, const RGB& b) {
      for (int c = 0; c < 3; ++c)
        if (std::abs(a[c] - b[c]) > 1e-4f * std::max(a[c], b[c])) return true;
      return false;
    };
    for (const RGB& s : samples)
      if (differs(s, samples.front()) && warned_.insert(m).second) {
        warn(primitive.loc,
             "radiosity: this shape's reflectance varies over its surface; each patch takes "
             "its average");
        return;
      }
  }

  static std::string describe(unsigned flags) {
    std::string s;
    auto add = [&](unsigned bit, const char* name) {
      if (!(flags & bit)) return;
      if (!s.empty()) s += ", ";
      s += name;
    };
    add(kDiffuse, "diffuse");
    add(kGlossy, "glossy");
    add(kSpecular, "specular");
    add(kTransmission, "transmissive");
    return s.empty() ? "no lobe" : s;
  }

  bool warn_;
  ScratchBuffer scratch_;
  std::set<const Material*> warned_;  // one warning per material
};

namespace {

// A surface point of a shape sample taken to the world, as materials and lights read it.
SurfaceInteraction surface_point(const ShapeSample& s, const Transform& to_world) {
  SurfaceInteraction si;
  si.p = to_world.point(s.p);
  si.n = normalize(to_world.normal(s.n));
  si.ns = si.n;
  Vec3 t, b;
  coordinate_system(si.n, &t, &b);
  si.dpdu = t;
  si.uv = s.uv;
  si.wo = si.n;
  return si;
}

// Stratified points of primitive `prim` of `g` in the cell [u0, u1] x [v0, v1] of its
// sampling domain.
std::vector<SurfaceInteraction> cell_points(const Geometry& g, int prim, const Transform& to_world,
                                            Point2 lo, Point2 hi) {
  std::vector<SurfaceInteraction> points;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      Point2 u(lerp((i + 0.5f) / 2, lo.x, hi.x), lerp((j + 0.5f) / 2, lo.y, hi.y));
      points.push_back(surface_point(g.sample(prim, u), to_world));
    }
  return points;
}

}  // namespace

Point3 Patch::centre() const {
  Vec3 sum(0, 0, 0);
  for (int i = 0; i < corner_count; ++i) sum += corners[i];
  return sum / float(corner_count);
}

Point3 Patch::point(float a, float b) const {
  if (corner_count == 3) return corners[0] * (1 - a - b) + corners[1] * a + corners[2] * b;
  Point3 bottom = corners[0] * (1 - a) + corners[1] * a;
  Point3 top = corners[3] * (1 - a) + corners[2] * a;
  return bottom * (1 - b) + top * b;
}

std::array<float, 2> Patch::raw_coordinates(const Point3& p) const {
  if (corner_count == 3) {
    // Barycentrics from the sub-triangle areas (projected on the normal).
    Vec3 e1 = corners[1] - corners[0], e2 = corners[2] - corners[0], d = p - corners[0];
    float denom = dot(cross(e1, e2), normal);
    if (!(std::abs(denom) > 0)) return {0, 0};
    float b1 = dot(cross(d, e2), normal) / denom;
    float b2 = dot(cross(e1, d), normal) / denom;
    return {b1, b2};
  }
  // Inverse bilinear map of a planar quad: Newton's method on the two in-plane equations,
  // exact in one step for parallelograms.
  float s = 0.5f, t = 0.5f;
  for (int iteration = 0; iteration < 8; ++iteration) {
    Vec3 r = p - point(s, t);
    Vec3 ps = (corners[1] - corners[0]) * (1 - t) + (corners[2] - corners[3]) * t;
    Vec3 pt = (corners[3] - corners[0]) * (1 - s) + (corners[2] - corners[1]) * s;
    float a = dot(ps, ps), b = dot(ps, pt), c = dot(pt, pt);
    float det = a * c - b * b;
    if (!(det > 0)) break;
    float rs = dot(ps, r), rt = dot(pt, r);
    float ds = (c * rs - b * rt) / det, dt = (a * rt - b * rs) / det;
    s += ds;
    t += dt;
    if (std::abs(ds) + std::abs(dt) < 1e-7f) break;
  }
  return {s, t};
}

std::array<float, 2> Patch::coordinates(const Point3& p) const {
  // Hits on an edge can land a rounding error outside.
  auto [a, b] = raw_coordinates(p);
  a = std::clamp(a, 0.0f, 1.0f);
  b = std::clamp(b, 0.0f, 1.0f);
  if (corner_count == 3 && a + b > 1) {
    float sum = a + b;
    a /= sum;
    b /= sum;
  }
  return {a, b};
}

PatchScene::PatchScene(const Scene& scene, const PatchOptions& options)
    : all_two_sided_(options.all_two_sided) {
  ResponseReader reader(options.material_warnings);
  float scale = std::max(1e-6f, length(scene.bounds().max - scene.bounds().min));
  for (const PlacedPrimitive& placed : scene.geometry->placed_primitives()) {
    if (placed.primitive->geometry->primitive_count() == 0) continue;
    const std::string& group =
        placed.instance.empty() ? placed.primitive->group : placed.instance;
    if (group != group_names_[current_group_]) {
      auto known = std::find(group_names_.begin(), group_names_.end(), group);
      current_group_ = int(known - group_names_.begin());
      if (known == group_names_.end()) group_names_.push_back(group);
    }
    if (!ResponseReader::meshable(placed.primitive->material)) {
      ++stats_.pass_through;
      continue;
    }
    if (placed.primitive->geometry->mesh())
      add_mesh(placed, reader, scale);
    else
      add_analytic(placed, reader, scale, std::max(1, options.divisions));
  }
  build_geometry();
}

// Triangles, and two consecutive triangles sharing an edge in one plane as the quad of the
// input they were (MGF faces, quads of meshes).
void PatchScene::add_mesh(const PlacedPrimitive& placed, ResponseReader& reader, float scale) {
  const Primitive& primitive = *placed.primitive;
  const Geometry& g = *primitive.geometry;
  const TriangleMesh& mesh = *g.mesh();
  const Transform& T = placed.to_world;
  auto light_of = [&](size_t prim) {
    return primitive.area_lights.empty() ? nullptr : primitive.area_lights[prim];
  };
  auto triangle = [&](size_t tri) {
    auto corner = [&](int k) { return T.point(mesh.positions[mesh.indices[3 * tri + k]]); };
    // Geometric orientation as the hit records give it (flips applied).
    Point3 v0 = corner(0), v1 = corner(1), v2 = corner(2);
    Normal3 n = normalize(T.normal(g.sample(int(tri), {0.3f, 0.3f}).n));
    if (dot(cross(v1 - v0, v2 - v0), n) < 0) std::swap(v1, v2);
    return std::array<Point3, 4>{v0, v1, v2, v2};
  };
  size_t count = mesh.triangle_count();
  for (size_t tri = 0; tri < count; ++tri) {
    std::array<Point3, 4> v = triangle(tri);
    int corners = 3;
    std::vector<SurfaceInteraction> points = cell_points(g, int(tri), T, {0, 0}, {1, 1});
    bool next_alike = tri + 1 < count && (light_of(tri) == nullptr) == (light_of(tri + 1) == nullptr);
    if (next_alike) {
      std::array<Point3, 4> w = triangle(tri + 1);
      for (int i = 0; i < 3 && corners == 3; ++i) {
        const Point3 &p = v[i], &q = v[(i + 1) % 3], &r = v[(i + 2) % 3];
        for (int j = 0; j < 3; ++j) {
          if (!(w[j] == q && w[(j + 1) % 3] == p)) continue;
          std::array<Point3, 4> quad{q, r, p, w[(j + 2) % 3]};
          if (is_planar_convex(quad, scale)) {
            v = quad;
            corners = 4;
            auto more = cell_points(g, int(tri + 1), T, {0, 0}, {1, 1});
            points.insert(points.end(), more.begin(), more.end());
          }
          break;
        }
      }
    }
    SurfaceResponse r = reader.average(primitive, points, light_of(tri));
    add_polygon(v, corners, r, primitive.one_sided);
    if (corners == 4) ++tri;
  }
}

// A grid over the sampling domain (one cell for a flat bilinear quad); rows that collapse to
// a point (poles, disk centres) give triangles, cells that are not planar two triangles.
void PatchScene::add_analytic(const PlacedPrimitive& placed, ResponseReader& reader, float scale,
                              int divisions) {
  const Primitive& primitive = *placed.primitive;
  const Geometry& g = *primitive.geometry;
  const Transform& T = placed.to_world;
  for (size_t prim = 0; prim < g.primitive_count(); ++prim) {
    const Light* light = primitive.area_lights.empty() ? nullptr : primitive.area_lights[prim];
    int n = flat_bilinear_quad(g, int(prim), T, scale) ? 1 : divisions;
    auto at = [&](int i, int j) { return T.point(g.sample(int(prim), {float(i) / n, float(j) / n}).p); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        Point2 lo(float(i) / n, float(j) / n), hi(float(i + 1) / n, float(j + 1) / n);
        std::array<Point3, 4> cell{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
        std::vector<SurfaceInteraction> points = cell_points(g, int(prim), T, lo, hi);
        SurfaceResponse r = reader.average(primitive, points, light);
        // Drop repeated corners (a pole), then orient by the surface's normal.
        std::array<Point3, 4> v;
        int count = 0;
        float eps = 1e-6f * scale;
        for (int k = 0; k < 4; ++k)
          if (count == 0 || distance(cell[k], v[count - 1]) > eps) v[count++] = cell[k];
        if (count == 4 && distance(v[3], v[0]) <= eps) count = 3;
        if (count < 3) {
          ++stats_.zero_area;
          continue;
        }
        if (dot(polygon_normal(v, count), points.front().n) < 0) std::swap(v[1], v[count - 1]);
        if (count == 4 && !is_planar_convex(v, scale)) {
          ++stats_.non_planar;
          add_polygon({v[0], v[1], v[2], v[2]}, 3, r, primitive.one_sided);
          add_polygon({v[0], v[2], v[3], v[3]}, 3, r, primitive.one_sided);
          continue;
        }
        add_polygon(v, count, r, primitive.one_sided);
      }
  }
}

PatchScene::PatchScene(std::vector<Patch> patches, std::vector<bool> one_sided) {
  one_sided.resize(patches.size(), false);
  for (size_t i = 0; i < patches.size(); ++i) {
    const Patch& p = patches[i];
    add_polygon(p.corners, p.corner_count,
                SurfaceResponse{p.reflectance, p.reflectance, p.emission, RGB(0)}, one_sided[i]);
  }
  build_geometry();
}

PatchScene::~PatchScene() = default;

void PatchScene::add_polygon(const std::array<Point3, 4>& corners, int count,
                             const SurfaceResponse& response, bool one_sided) {
  one_sided = one_sided && !all_two_sided_;
  float area = polygon_area(corners, count);
  if (!(area > 0)) {
    ++stats_.zero_area;
    return;
  }
  ++(count == 4 ? stats_.quads : stats_.triangles);
  Patch front;
  front.corners = corners;
  front.corner_count = count;
  front.normal = polygon_normal(corners, count);
  front.area = area;
  front.reflectance = response.rho_front;
  front.emission = response.e_front;
  int index = int(patches_.size());
  patches_.push_back(front);
  one_sided_.push_back(one_sided);
  group_of_.push_back(current_group_);
  total_area_ += area;
  if (one_sided) return;
  Patch back = front;
  // The same polygon wound the other way round.
  for (int i = 0; i < count; ++i) back.corners[i] = corners[count - 1 - i];
  back.normal = -front.normal;
  back.reflectance = response.rho_back;
  back.emission = response.e_back;
  back.twin = index;
  patches_[index].twin = index + 1;
  patches_.push_back(back);
  one_sided_.push_back(true);  // only fronts are meshed; see build_geometry
  group_of_.push_back(current_group_);
  total_area_ += area;
}

void PatchScene::build_geometry() {
  // One Embree triangle mesh for the fronts of two-sided polygons and one for one-sided
  // ones (their backs pass rays through); back twins are found from their fronts' hits.
  std::array<TriangleMesh, 2> meshes;
  for (int i = 0; i < int(patches_.size()); ++i) {
    const Patch& p = patches_[i];
    if (p.twin >= 0 && p.twin < i) continue;  // a back twin
    int side = p.twin >= 0 ? 0 : 1;
    TriangleMesh& m = meshes[side];
    auto add = [&](int a, int b, int c) {
      int base = int(m.positions.size());
      m.positions.insert(m.positions.end(), {p.corners[a], p.corners[b], p.corners[c]});
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
      triangle_sides_[side].push_back({p.normal, i, p.twin});
    };
    add(0, 1, 2);
    if (p.corner_count == 4) add(0, 2, 3);
  }
  visibility_material_ = material_registry().create("diffuse", ParamDict(), MaterialContext{}, {});
  std::vector<Primitive> world;
  for (int side = 0; side < 2; ++side) {
    Primitive prim;
    prim.geometry = std::make_shared<TriangleMeshGeometry>(std::move(meshes[side]));
    prim.material = visibility_material_.get();
    prim.one_sided = side == 1;
    world.push_back(std::move(prim));
  }
  geometry_ = std::make_unique<EmbreeScene>(std::move(world),
                                            std::map<std::string, std::vector<Primitive>>{},
                                            std::vector<InstancePlacement>{});
}

std::optional<PatchHit> PatchScene::intersect(const Ray& ray) const {
  std::optional<SurfaceInteraction> si = geometry_->intersect(ray);
  if (!si) return std::nullopt;
  int patch = side_reached(triangle_sides_[si->geometry_index][si->primitive_index], ray.d);
  if (patch < 0) return std::nullopt;  // cannot happen: one-sided backs pass
  return PatchHit{patch, si->p, si->t};
}

void PatchScene::intersect_packet(std::span<const PacketRay> rays,
                                  std::span<PatchHit> hits) const {
  std::array<PacketHit, EmbreeScene::kPacketSize> found;
  geometry_->intersect_packet(rays, found);
  for (size_t i = 0; i < rays.size(); ++i) {
    hits[i] = PatchHit{};
    if (found[i].geometry < 0) continue;
    int patch = side_reached(triangle_sides_[found[i].geometry][found[i].primitive], rays[i].d);
    hits[i] = PatchHit{patch, rays[i].o + rays[i].d * found[i].t, found[i].t};
  }
}

bool PatchScene::occluded(const Point3& a, const Normal3& na, const Point3& b,
                          const Normal3& nb) const {
  SurfaceInteraction from, to;
  from.p = a;
  from.n = na;
  to.p = b;
  to.n = nb;
  Point3 target = to.offset_origin(a - b);
  return geometry_->occluded(from.spawn_ray_to(target));
}

}  // namespace entropic
