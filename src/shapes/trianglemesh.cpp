// pbrt-v4's "trianglemesh" shape: an indexed triangle mesh given inline.
#include "shapes/mesh_params.h"
#include "shapes/triangle_mesh_geometry.h"

namespace entropic {

namespace {

std::vector<std::shared_ptr<Geometry>> create_triangle_mesh(const ParamDict& params,
                                                            const ShapeContext& ctx) {
  auto mesh = read_inline_mesh<TriangleMesh>(params, "trianglemesh", 3);
  mesh.tangents = params.get_vector3s("S");
  check_per_vertex(params, "S", mesh.tangents.size(), mesh.positions.size());
  // Per-face ptex indices: validated as pbrt-v4 does, unused since entropic has no ptex.
  std::vector<int> face_indices = params.get_ints("faceIndices");
  if (!face_indices.empty() && face_indices.size() != mesh.triangle_count())
    throw_error(params.find("faceIndices")->loc, "\"faceIndices\" has {} values for {} triangles",
                face_indices.size(), mesh.triangle_count());
  return {make_triangle_mesh_geometry(std::move(mesh), ctx)};
}

const Registrar kRegistrar(
    shape_registry(),
    PluginInfo{"", "trianglemesh", "Indexed triangle mesh given inline",
               {{"P", "point3", "", "vertex positions (required)"},
                {"indices", "integer", "",
                 "three vertex indices per triangle; optional if P has 3 vertices"},
                {"N", "normal", "", "per-vertex shading normals"},
                {"uv", "point2", "", "per-vertex texture coordinates"},
                {"S", "vector3", "", "per-vertex shading tangents"},
                {"faceIndices", "integer", "",
                 "per-triangle ptex face indices (checked, unused: no ptex textures)"}}},
    create_triangle_mesh);

}  // namespace

}  // namespace entropic
