#include "mgf/mgf_exposure.h"

#include <algorithm>

namespace entropic {

namespace {

double mesh_area(const MgfMesh& mesh) {
  double area = 0;
  for (size_t i = 0; i < mesh.indices.size(); i += 3) {
    const Point3& a = mesh.p[size_t(mesh.indices[i])];
    area += 0.5 * double(length(cross(mesh.p[size_t(mesh.indices[i + 1])] - a,
                                      mesh.p[size_t(mesh.indices[i + 2])] - a)));
  }
  return area;
}

}  // namespace

std::optional<double> mgf_mean_radiance(const MgfScene& scene) {
  double power = 0, area = 0, reflected = 0;
  for (const MgfMesh& mesh : scene.meshes) {
    const MgfMaterial& m = scene.materials[size_t(mesh.material)];
    double a = mesh_area(mesh);
    area += a;
    // Light that a surface transmits stays in the room as much as light it reflects.
    reflected += a * std::min(m.rd + m.rs + m.td + m.ts, 1.0);
    power += a * m.ed / kMgfLuminousEfficacy * (m.sides == 2 ? 2 : 1);
  }
  if (!(power > 0) || !(area > 0)) return std::nullopt;
  // A room of white walls would never settle; 0.95 keeps the estimate finite.
  double rho = std::min(reflected / area, 0.95);
  return power / (kPi * area * (1 - rho));
}

std::optional<double> mgf_auto_iso(const MgfScene& scene) {
  constexpr double kMiddleGrey = 0.18;
  auto mean = mgf_mean_radiance(scene);
  if (!mean) return std::nullopt;
  return 100 * kMiddleGrey / *mean;
}

}  // namespace entropic
