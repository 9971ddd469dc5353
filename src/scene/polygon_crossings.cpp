#include "scene/polygon_crossings.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <stdexcept>

#include "scene/embree_device.h"

namespace entropic {

namespace {

// The context of intersect_every(): Embree hands the geometry's filter the context it was
// given, so the filter finds the query's output through it.
struct CollectContext {
  RTCIntersectContext context;  // first, so that the filter's pointer is this struct's
  std::vector<PolygonHit>* hits;
};

void record_and_reject(const RTCFilterFunctionNArguments* args) {
  auto* collect = reinterpret_cast<const CollectContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    // Embree's Ng faces the side the corners wind counter-clockwise around (a test checks).
    Vec3 ng(RTCHitN_Ng_x(args->hit, args->N, i), RTCHitN_Ng_y(args->hit, args->N, i),
            RTCHitN_Ng_z(args->hit, args->N, i));
    collect->hits->push_back(PolygonHit{RTCRayN_tfar(args->ray, args->N, i),
                                        int(RTCHitN_primID(args->hit, args->N, i)), ng});
    args->valid[i] = 0;
  }
}

}  // namespace

struct PolygonCrossings::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

PolygonCrossings::PolygonCrossings(std::span<const Polygon> polygons)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.device = new_embree_device();
  s.scene = rtcNewScene(s.device);
  // Embree's defaults, medium quality and no flags: on bench/complexity.sh's spheres high
  // quality traced 3% slower and RTC_SCENE_FLAG_COMPACT 40% slower.
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_MEDIUM);
  if (!polygons.empty()) {
    RTCGeometry g = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_QUAD);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4 * polygons.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), polygons.size()));
    if (vertices && indices)
      for (size_t k = 0; k < polygons.size(); ++k) {
        const Polygon& p = polygons[k];
        for (int c = 0; c < 4; ++c) {
          // Embree splits a quad into (v0, v1, v3) and (v2, v3, v1): with v3 = v2 the first is
          // the triangle and the second has no area.
          const Point3& v = p.corners[c < p.corner_count ? c : 2];
          float* out = vertices + 3 * (4 * k + c);
          out[0] = v.x;
          out[1] = v.y;
          out[2] = v.z;
          indices[4 * k + c] = unsigned(4 * k + c);
        }
      }
    // A geometry's own filter, not the context's: the scene flag a context filter needs
    // makes Embree call it for every geometry of the scene.
    rtcSetGeometryIntersectFilterFunction(g, record_and_reject);
    rtcCommitGeometry(g);
    rtcAttachGeometry(s.scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(s.scene);
  if (RTCError e = rtcGetDeviceError(s.device); e != RTC_ERROR_NONE)
    throw std::runtime_error(fmt::format("building the polygons' Embree scene: error {}", int(e)));
}

PolygonCrossings::~PolygonCrossings() = default;

void PolygonCrossings::intersect_every(const PacketRay& ray, std::vector<PolygonHit>* hits) const {
  CollectContext collect;
  rtcInitIntersectContext(&collect.context);
  collect.hits = hits;
  RTCRayHit rh;
  rh.ray.org_x = ray.o.x;
  rh.ray.org_y = ray.o.y;
  rh.ray.org_z = ray.o.z;
  rh.ray.dir_x = ray.d.x;
  rh.ray.dir_y = ray.d.y;
  rh.ray.dir_z = ray.d.z;
  rh.ray.tnear = ray.tnear;
  rh.ray.tfar = ray.tfar;
  rh.ray.time = 0;
  rh.ray.mask = ~0u;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &collect.context, &rh);
}

}  // namespace entropic
