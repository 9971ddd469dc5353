// Radiosity's input: the scene's surfaces as planar patches (triangles and convex quads), each
// with one diffuse reflectance and one emitted radiosity, and an Embree scene of them that
// every radiosity ray query uses (form-factor visibility, power shooting, camera rays), so
// that what is meshed is exactly what is seen.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/interaction.h"
#include "core/rgb.h"
#include "scene/embree_scene.h"

namespace entropic {

struct Scene;
class Material;
struct SurfaceResponse;
class ResponseReader;

struct Patch {
  // Counter-clockwise seen from the front (the side `normal` points to); corners[3] is unused
  // for triangles.
  std::array<Point3, 4> corners;
  int corner_count = 3;
  Normal3 normal;
  float area = 0;
  RGB reflectance;  // diffuse reflectance rho
  RGB emission;     // emitted radiosity E = pi L_e (a diffuse emitter)
  // The patch on the other side of the same polygon (surfaces that are not one-sided
  // reflect on both sides, and each side has its own radiosity), or -1.
  int twin = -1;

  Point3 centre() const;
  // The point at patch coordinates (a, b): bilinear (s, t) for quads, barycentrics (b1, b2)
  // of corners 1 and 2 for triangles.
  Point3 point(float a, float b) const;
  // The patch coordinates of a point on (or next to) the patch, kept inside the patch.
  std::array<float, 2> coordinates(const Point3& p) const;

 private:
  std::array<float, 2> raw_coordinates(const Point3& p) const;
};

float triangle_area(const Point3& a, const Point3& b, const Point3& c);

struct PatchOptions {
  int divisions = 8;  // analytic shapes (spheres, disks, ...) become divisions^2 cells
  // Every polygon two patches, one-sided surfaces too (scene complexity: a global line
  // crosses every surface, and the side it leaves from is a segment's end).
  bool all_two_sided = false;
  // Warnings about materials radiosity approximates (not for purely geometric uses).
  bool material_warnings = true;
};

// What meshing the scene met; counted, never fatal.
struct PatchStats {
  size_t quads = 0, triangles = 0;
  size_t zero_area = 0;      // degenerate polygons, dropped
  size_t non_planar = 0;     // curved bilinear cells split into two triangles
  size_t pass_through = 0;   // primitives without a BSDF ("interface"), not meshed
};

// The hit of a radiosity ray: the patch on the side the ray arrived from and the hit point.
struct PatchHit {
  int patch = -1;
  Point3 p;
  float t = 0;
};

class PatchScene {
 public:
  // Meshes every primitive of `scene`. Warns once per material that is not purely diffuse
  // (its hemispherical albedo is used) or whose reflectance varies over a patch (averaged).
  PatchScene(const Scene& scene, const PatchOptions& options);
  // A scene of the given patches (tests).
  explicit PatchScene(std::vector<Patch> patches, std::vector<bool> one_sided = {});
  PatchScene(const PatchScene&) = delete;
  PatchScene& operator=(const PatchScene&) = delete;
  ~PatchScene();

  const std::vector<Patch>& patches() const { return patches_; }
  const PatchStats& stats() const { return stats_; }
  float total_area() const { return total_area_; }  // A_T, over all patches
  // The ObjectInstance a patch was meshed from, else its shape's group (an MGF object); ""
  // for neither and for hand-made patches.
  const std::string& group(int patch) const { return group_names_[group_of_[patch]]; }
  Bounds3 bounds() const { return geometry_->bounds(); }

  // The first patch side the ray reaches (the backs of one-sided polygons are invisible).
  std::optional<PatchHit> intersect(const Ray& ray) const;
  // The same for up to EmbreeScene::kPacketSize rays traced together, each from its tnear:
  // hits[i].patch is -1 where ray i meets nothing.
  void intersect_packet(std::span<const PacketRay> rays, std::span<PatchHit> hits) const;
  // Whether the open segment from a to b is blocked, both points lying on patches.
  bool occluded(const Point3& a, const Normal3& na, const Point3& b, const Normal3& nb) const;
  // Whether anything blocks the ray before its tmax.
  bool occluded(const Ray& ray) const { return geometry_->occluded(ray); }

 private:
  void add_mesh(const PlacedPrimitive& placed, ResponseReader& reader, float scale);
  void add_analytic(const PlacedPrimitive& placed, ResponseReader& reader, float scale,
                    int divisions);
  void add_polygon(const std::array<Point3, 4>& corners, int count,
                   const SurfaceResponse& response, bool one_sided);
  void build_geometry();

  std::vector<Patch> patches_;
  std::vector<bool> one_sided_;  // per front patch (polygon)
  std::vector<int> group_of_;  // per patch, into group_names_
  std::vector<std::string> group_names_ = {""};
  int current_group_ = 0;  // of the primitive being meshed
  bool all_two_sided_ = false;
  // Per Embree triangle of the two meshes (two-sided, one-sided): the polygon's normal, its
  // front patch and that patch's twin.
  struct TriangleSides {
    Normal3 normal;
    int front = -1, back = -1;
  };
  std::array<std::vector<TriangleSides>, 2> triangle_sides_;
  // The side of the triangle's polygon a ray with direction d reaches (-1: a one-sided back).
  int side_reached(const TriangleSides& sides, const Vec3& d) const {
    return dot(d, sides.normal) > 0 ? sides.back : sides.front;
  }
  std::array<std::vector<Point3>, 2> positions_;
  PatchStats stats_;
  float total_area_ = 0;
  std::shared_ptr<const Material> visibility_material_;  // what Embree's primitives carry
  std::unique_ptr<EmbreeScene> geometry_;
};

}  // namespace entropic
