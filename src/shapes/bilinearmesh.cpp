// pbrt-v4's "bilinearmesh" shape: bilinear patches given inline, four vertex indices per
// patch in the order p00 p10 p01 p11. pbrt-v4's "emissionfilename" (image-driven sampling
// of emissive patches) is not supported, so not declared.
#include "shapes/bilinear_patch_geometry.h"
#include "shapes/mesh_params.h"

namespace entropic {

namespace {

std::vector<std::shared_ptr<Geometry>> create_bilinear_mesh(const ParamDict& params,
                                                            const ShapeContext& ctx) {
  auto mesh = read_inline_mesh<BilinearMesh>(params, "bilinearmesh", 4);
  return {make_bilinear_patch_geometry(std::move(mesh), ctx)};
}

const Registrar kRegistrar(
    shape_registry(),
    PluginInfo{"", "bilinearmesh", "Bilinear patches, intersected exactly",
               {{"P", "point3", "", "vertex positions (required)"},
                {"indices", "integer", "",
                 "four vertex indices per patch (p00 p10 p01 p11); optional if P has 4 vertices"},
                {"N", "normal", "", "per-vertex shading normals"},
                {"uv", "point2", "", "per-vertex texture coordinates"}}},
    create_bilinear_mesh);

}  // namespace

}  // namespace entropic
