#include "scene/embree_scene.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "core/rng.h"
#include "scene/embree_device.h"

namespace entropic {

namespace {

static_assert(sizeof(Point3) == 3 * sizeof(float), "Embree reads positions as packed float3");
static_assert(sizeof(int) == sizeof(unsigned), "Embree reads indices as uint3");
static_assert(sizeof(CurveVertex) == 4 * sizeof(float), "Embree reads curve vertices as float4");

// Embree's callbacks get the Primitive as their user pointer, and the ray in the space of the
// geometry (instance space inside an instance), as Geometry expects it.
const Primitive& primitive_of(void* user) { return *static_cast<const Primitive*>(user); }

Ray ray_from(RTCRayN* rays, unsigned n, unsigned i) {
  return Ray{{RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i), RTCRayN_org_z(rays, n, i)},
             {RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i), RTCRayN_dir_z(rays, n, i)},
             RTCRayN_tfar(rays, n, i), RTCRayN_time(rays, n, i)};
}

// Whether a hit does not count: the back of a one-sided surface, or cut out by alpha.
bool passes_through(const Primitive& primitive, int prim, const Ray& ray,
                    const PrimitiveHit& hit) {
  const Geometry& geometry = *primitive.geometry;
  if (primitive.one_sided && !(dot(geometry.hit_normal(prim, ray, hit), ray.d) < 0)) return true;
  if (!primitive.alpha) return false;
  SurfaceInteraction si = geometry.interaction(prim, ray, hit);
  float a = primitive.alpha->evaluate_float({si.p, si.n, si.uv});
  if (a >= 1) return false;
  if (a <= 0) return true;
  return hash_float(ray.o, ray.d) >= a;
}

void user_bounds(const RTCBoundsFunctionArguments* args) {
  Bounds3 b = primitive_of(args->geometryUserPtr).geometry->primitive_bounds(int(args->primID));
  *args->bounds_o = RTCBounds{b.min.x, b.min.y, b.min.z, 0, b.max.x, b.max.y, b.max.z, 0};
}

// The closest hit with t in (tmin, ray.tmax) that counts (passes_through): a quadric has at
// most two roots along a ray, so the loop ends after the second. The search restarts just
// beyond the hit's float t, which may have been rounded down from the root.
std::optional<PrimitiveHit> visible_hit(const Primitive& primitive, int prim, const Ray& ray,
                                        float tmin) {
  std::optional<PrimitiveHit> hit = primitive.geometry->intersect(prim, ray, tmin);
  while (hit && hit->t < ray.tmax && passes_through(primitive, prim, ray, *hit))
    hit = primitive.geometry->intersect(prim, ray, std::nextafter(hit->t, kInfinity));
  if (hit && !(hit->t < ray.tmax)) return std::nullopt;
  return hit;
}

void user_intersect(const RTCIntersectFunctionNArguments* args) {
  const Primitive& primitive = primitive_of(args->geometryUserPtr);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    std::optional<PrimitiveHit> hit = visible_hit(primitive, int(args->primID),
                                                  ray_from(rays, args->N, i),
                                                  RTCRayN_tnear(rays, args->N, i));
    if (!hit) continue;
    RTCRayN_tfar(rays, args->N, i) = hit->t;
    RTCHitN_u(hits, args->N, i) = hit->u;
    RTCHitN_v(hits, args->N, i) = hit->v;
    // The normal Embree reports is unused: interaction() computes the real one.
    RTCHitN_Ng_x(hits, args->N, i) = 0;
    RTCHitN_Ng_y(hits, args->N, i) = 0;
    RTCHitN_Ng_z(hits, args->N, i) = 1;
    RTCHitN_primID(hits, args->N, i) = args->primID;
    RTCHitN_geomID(hits, args->N, i) = args->geomID;
    RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
  }
}

void user_occluded(const RTCOccludedFunctionNArguments* args) {
  const Primitive& primitive = primitive_of(args->geometryUserPtr);
  if (!primitive.blocks_shadow_rays) return;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (visible_hit(primitive, int(args->primID), ray_from(args->ray, args->N, i),
                    RTCRayN_tnear(args->ray, args->N, i)))
      RTCRayN_tfar(args->ray, args->N, i) = -kInfinity;
  }
}

// Embree's record of a ray to trace and of its (not yet found) hit.
RTCRayHit ray_hit(const Point3& o, const Vec3& d, float tnear, float tfar, float time,
                  unsigned id) {
  RTCRayHit rh;
  rh.ray.org_x = o.x;
  rh.ray.org_y = o.y;
  rh.ray.org_z = o.z;
  rh.ray.dir_x = d.x;
  rh.ray.dir_y = d.y;
  rh.ray.dir_z = d.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = time;
  rh.ray.mask = ~0u;
  rh.ray.id = id;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// For one-sided or alpha-masked triangle meshes (closest-hit and occlusion queries): Embree
// offers each candidate hit, with the ray's tfar at its distance; a rejected hit lets
// traversal go on behind it.
void filter_hits(const RTCFilterFunctionNArguments* args) {
  const Primitive& primitive = primitive_of(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    PrimitiveHit hit{RTCRayN_tfar(args->ray, args->N, i), RTCHitN_u(args->hit, args->N, i),
                     RTCHitN_v(args->hit, args->N, i)};
    if (passes_through(primitive, int(RTCHitN_primID(args->hit, args->N, i)),
                       ray_from(args->ray, args->N, i), hit))
      args->valid[i] = 0;
  }
}

// Shadow rays of triangle meshes that do not block them: every candidate hit is rejected,
// so traversal goes on behind the surface.
void reject_hits(const RTCFilterFunctionNArguments* args) {
  for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
}

}  // namespace

struct EmbreeScene::Impl {
  // An instance definition: its own Embree scene over primitives in instance space.
  struct Definition {
    RTCScene scene = nullptr;
    std::vector<Primitive> primitives;
  };
  struct Placement {
    const Definition* definition;
    Transform instance_to_world;
    std::string name;  // the ObjectInstance's
    std::vector<Transform> steps;  // a moving instance's poses (InstancePlacement::steps)

    // Where the instance is at a ray's time: for a moving one, its two poses around that time
    // blended linearly, as Embree placed it when it intersected the ray.
    Transform at(float time) const {
      if (steps.empty()) return instance_to_world;
      float segments = float(steps.size() - 1), scaled = std::clamp(time, 0.0f, 1.0f) * segments;
      size_t k = std::min(size_t(scaled), steps.size() - 2);
      float u = scaled - float(k);
      const Matrix4 &a = steps[k].matrix(), &b = steps[k + 1].matrix();
      Matrix4 m = a;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) m.m[i][j] = a.m[i][j] + (b.m[i][j] - a.m[i][j]) * u;
      return Transform(m);
    }
  };

  RTCDevice device = nullptr;
  RTCScene world = nullptr;
  // World geometry IDs are world primitive indices, then world_.size() + placement index.
  std::vector<Primitive> world_primitives;
  std::map<std::string, Definition> definitions;
  std::vector<Placement> placements;
  Bounds3 bounds;

  std::mutex error_mutex;
  std::string errors;  // what Embree reported, for the exception

  static void record_error(void* user, RTCError code, const char* message) {
    auto* impl = static_cast<Impl*>(user);
    std::lock_guard lock(impl->error_mutex);
    if (!impl->errors.empty()) impl->errors += "; ";
    impl->errors += fmt::format("Embree error {}: {}", int(code), message ? message : "");
  }
  void check(const char* stage) {
    std::lock_guard lock(error_mutex);
    if (!errors.empty()) throw std::runtime_error(fmt::format("{}: {}", stage, errors));
  }

  // Measured on 0.5M triangles of a subdivision surface plus spheres, 2M incoherent rays:
  // RTC_BUILD_QUALITY_HIGH built 2.5x slower with no trace gain above the noise, and
  // RTC_SCENE_FLAG_ROBUST traced ~5% slower; so Embree's defaults (medium quality, no flags).
  RTCScene new_scene() {
    RTCScene scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
    return scene;
  }

  // The filters of natively intersected geometry (triangles, curves).
  static void set_filters(RTCGeometry g, const Primitive& primitive) {
    bool filtered = primitive.one_sided || primitive.alpha;
    if (filtered) rtcSetGeometryIntersectFilterFunction(g, filter_hits);
    if (!primitive.blocks_shadow_rays)
      rtcSetGeometryOccludedFilterFunction(g, reject_hits);
    else if (filtered)
      rtcSetGeometryOccludedFilterFunction(g, filter_hits);
  }

  static RTCGeometryType curve_geometry_type(CurveSegments::Type type) {
    switch (type) {
      case CurveSegments::Type::Flat: return RTC_GEOMETRY_TYPE_FLAT_BEZIER_CURVE;
      case CurveSegments::Type::Ribbon: return RTC_GEOMETRY_TYPE_NORMAL_ORIENTED_BEZIER_CURVE;
      case CurveSegments::Type::Cylinder: return RTC_GEOMETRY_TYPE_ROUND_BEZIER_CURVE;
    }
    return RTC_GEOMETRY_TYPE_FLAT_BEZIER_CURVE;
  }

  // `primitive` must stay where it is: Embree's callbacks keep its address.
  void attach(RTCScene scene, const Primitive& primitive, unsigned id) {
    const Geometry& geometry = *primitive.geometry;
    size_t count = geometry.primitive_count();
    if (count == 0) return;
    RTCGeometry g;
    if (const TriangleMesh* mesh = geometry.mesh()) {
      g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      // A new (Embree-padded) vertex buffer: Embree reads the last vertex with a 16-byte load.
      void* vertices = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                               sizeof(Point3), mesh->positions.size());
      if (vertices)
        std::memcpy(vertices, mesh->positions.data(), mesh->positions.size() * sizeof(Point3));
      std::vector<const TriangleMesh*> steps = geometry.motion_steps();
      if (!steps.empty()) {
        rtcSetGeometryTimeStepCount(g, unsigned(steps.size()));
        for (unsigned k = 1; k < steps.size(); ++k) {
          void* moved = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT3,
                                                sizeof(Point3), steps[k]->positions.size());
          if (moved)
            std::memcpy(moved, steps[k]->positions.data(),
                        steps[k]->positions.size() * sizeof(Point3));
        }
      }
      rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                 mesh->indices.data(), 0, 3 * sizeof(int), count);
      set_filters(g, primitive);
    } else if (const CurveSegments* curves = geometry.curves()) {
      g = rtcNewGeometry(device, curve_geometry_type(curves->type));
      void* vertices = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                               sizeof(CurveVertex), curves->vertices.size());
      if (vertices)
        std::memcpy(vertices, curves->vertices.data(),
                    curves->vertices.size() * sizeof(CurveVertex));
      if (!curves->normals.empty()) {
        void* normals = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_NORMAL, 0, RTC_FORMAT_FLOAT3,
                                                sizeof(Normal3), curves->normals.size());
        if (normals)
          std::memcpy(normals, curves->normals.data(), curves->normals.size() * sizeof(Normal3));
      }
      rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT,
                                 curves->first_vertex.data(), 0, sizeof(unsigned), count);
      set_filters(g, primitive);
    } else {
      g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(g, unsigned(count));
      rtcSetGeometryBoundsFunction(g, user_bounds, nullptr);
      rtcSetGeometryIntersectFunction(g, user_intersect);
      rtcSetGeometryOccludedFunction(g, user_occluded);
    }
    rtcSetGeometryUserData(g, const_cast<Primitive*>(&primitive));
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene, g, id);
    rtcReleaseGeometry(g);
  }

  void attach_instance(const Placement& placement, unsigned id) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, placement.definition->scene);
    std::vector<Transform> poses = placement.steps;
    if (poses.empty()) poses.push_back(placement.instance_to_world);
    rtcSetGeometryTimeStepCount(g, unsigned(poses.size()));
    for (unsigned k = 0; k < poses.size(); ++k) {
      float rows[12];
      const auto& m = poses[k].matrix().m;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) rows[4 * i + j] = m[i][j];
      rtcSetGeometryTransform(g, k, RTC_FORMAT_FLOAT3X4_ROW_MAJOR, rows);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(world, g, id);
    rtcReleaseGeometry(g);
  }

  ~Impl() {
    if (world) rtcReleaseScene(world);
    for (auto& [name, d] : definitions)
      if (d.scene) rtcReleaseScene(d.scene);
    if (device) rtcReleaseDevice(device);
  }
};

EmbreeScene::EmbreeScene(std::vector<Primitive> world,
                         std::map<std::string, std::vector<Primitive>> instances,
                         std::vector<InstancePlacement> placements)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.device = new_embree_device();
  rtcSetDeviceErrorFunction(s.device, &Impl::record_error, &s);

  for (auto& [name, primitives] : instances) {
    Impl::Definition& d = s.definitions[name];
    d.primitives = std::move(primitives);
    d.scene = s.new_scene();
    for (size_t i = 0; i < d.primitives.size(); ++i)
      s.attach(d.scene, d.primitives[i], unsigned(i));
    rtcCommitScene(d.scene);
    s.check(fmt::format("building object '{}'", name).c_str());
  }

  s.world_primitives = std::move(world);
  s.world = s.new_scene();
  for (size_t i = 0; i < s.world_primitives.size(); ++i)
    s.attach(s.world, s.world_primitives[i], unsigned(i));
  for (const InstancePlacement& p : placements) {
    auto it = s.definitions.find(p.name);
    if (it == s.definitions.end())
      throw std::runtime_error(fmt::format("object instance of undefined object '{}'", p.name));
    unsigned id = unsigned(s.world_primitives.size() + s.placements.size());
    s.placements.push_back({&it->second, p.instance_to_world, p.named ? p.name : "", p.steps});
    if (!it->second.primitives.empty()) s.attach_instance(s.placements.back(), id);
  }
  rtcCommitScene(s.world);
  s.check("building the scene");

  RTCBounds b;
  rtcGetSceneBounds(s.world, &b);
  if (b.lower_x <= b.upper_x)
    s.bounds = Bounds3{{b.lower_x, b.lower_y, b.lower_z}, {b.upper_x, b.upper_y, b.upper_z}};
}

EmbreeScene::~EmbreeScene() = default;

std::optional<SurfaceInteraction> EmbreeScene::intersect(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // tnear 0: rays leave surfaces already offset (SurfaceInteraction::spawn_ray).
  RTCRayHit rh = ray_hit(ray.o, ray.d, 0, ray.tmax, ray.time, 0);
  rtcIntersect1(impl_->world, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  PrimitiveHit hit{rh.ray.tfar, rh.hit.u, rh.hit.v};
  int prim = int(rh.hit.primID);
  const Primitive* primitive;
  SurfaceInteraction si;
  if (rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID) {
    primitive = &impl_->world_primitives[rh.hit.geomID];
    si = primitive->geometry->interaction(prim, ray, hit);
  } else {
    // Embree hit the instance with the ray taken to instance space unnormalised, so t holds
    // there too; the hit record is computed there and brought back.
    const Impl::Placement& placement =
        impl_->placements[rh.hit.instID[0] - impl_->world_primitives.size()];
    primitive = &placement.definition->primitives[rh.hit.geomID];
    const Transform to_world = placement.at(ray.time);
    Transform to_instance = to_world.inverse();
    Ray local{to_instance.point(ray.o), to_instance.vector(ray.d), ray.tmax, ray.time};
    si = primitive->geometry->interaction(prim, local, hit);
    si.p = to_world.point(si.p);
    si.n = normalize(to_world.normal(si.n));
    si.dndu = normal_derivative_to_world(to_world, si.ns, si.dndu);
    si.dndv = normal_derivative_to_world(to_world, si.ns, si.dndv);
    si.ns = normalize(to_world.normal(si.ns));
    si.dpdu = to_world.vector(si.dpdu);
    si.dpdv = to_world.vector(si.dpdv);
  }
  si.t = hit.t;
  si.wo = -normalize(ray.d);
  si.time = ray.time;
  si.geometry_index = rh.hit.geomID;
  si.primitive_index = rh.hit.primID;
  si.material = primitive->material;
  si.area_light = primitive->area_lights.empty() ? nullptr : primitive->area_lights[prim];
  si.media = primitive->media.is_transition() ? &primitive->media : nullptr;
  return si;
}

bool EmbreeScene::occluded(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = ray_hit(ray.o, ray.d, 0, ray.tmax, ray.time, 0).ray;
  rtcOccluded1(impl_->world, &context, &r);
  return r.tfar < 0;  // Embree sets tfar to -inf on a hit
}

void EmbreeScene::intersect_packet(std::span<const PacketRay> rays,
                                   std::span<PacketHit> hits) const {
  // A stream of single rays (rtcIntersect1M): global lines go every way, and for such
  // incoherent rays Embree's single-ray traversal beat rtcIntersect16's 16-wide packets by
  // 1.6x on bench/complexity.sh's 100k triangles.
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  std::array<RTCRayHit, kPacketSize> rh;
  const size_t n = std::min(rays.size(), size_t(kPacketSize));
  for (size_t i = 0; i < n; ++i)
    rh[i] = ray_hit(rays[i].o, rays[i].d, rays[i].tnear, rays[i].tfar, 0, unsigned(i));
  rtcIntersect1M(impl_->world, &context, rh.data(), unsigned(n), sizeof(RTCRayHit));
  for (size_t i = 0; i < n; ++i) {
    PacketHit& h = hits[i];
    h = PacketHit{};
    const RTCRayHit& r = rh[i];
    if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    bool instanced = r.hit.instID[0] != RTC_INVALID_GEOMETRY_ID;
    h.t = r.ray.tfar;
    h.geometry = int(instanced ? r.hit.instID[0] : r.hit.geomID);
    h.primitive = int(r.hit.primID);
  }
}

Bounds3 EmbreeScene::bounds() const { return impl_->bounds; }

std::vector<PlacedPrimitive> EmbreeScene::placed_primitives() const {
  std::vector<PlacedPrimitive> placed;
  for (const Primitive& p : impl_->world_primitives) placed.push_back({&p, Transform(), {}});
  for (const Impl::Placement& placement : impl_->placements)
    for (const Primitive& p : placement.definition->primitives)
      placed.push_back({&p, placement.instance_to_world, placement.name});
  return placed;
}

}  // namespace entropic
