// Meshing scenes into radiosity patches: quads recovered from triangle pairs, analytic shapes
// tessellated with outward normals, one-sided and pass-through surfaces, warnings.
#include <gtest/gtest.h>

#include "cli_helpers.h"
#include "radiosity/patches.h"
#include "render_helpers.h"

namespace entropic::test {
namespace {

struct Meshed {
  BuiltScene built;
  std::unique_ptr<PatchScene> patches;
};

Meshed mesh(const std::string& world, int divisions = 8) {
  Meshed m{build_scene(read_scene_string("WorldBegin\n" + world, "p.pbrt")), nullptr};
  m.patches = std::make_unique<PatchScene>(m.built.scene, PatchOptions{divisions});
  return m;
}

TEST(RadiosityPatches, TrianglePairsBecomeTheirQuadWithAPatchPerSide) {
  Meshed m = mesh(R"(Material "diffuse" "rgb reflectance" [ 0.2 0.4 0.6 ]
Shape "trianglemesh" "point3 P" [ 0 0 0  2 0 0  2 1 0  0 1 0 ] "integer indices" [ 0 1 2  0 2 3 ]
)");
  const auto& p = m.patches->patches();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].corner_count, 4);
  EXPECT_FLOAT_EQ(p[0].area, 2.0f);
  EXPECT_EQ(p[0].twin, 1);
  EXPECT_EQ(p[1].twin, 0);
  EXPECT_FLOAT_EQ(p[0].normal.z, 1.0f);
  EXPECT_FLOAT_EQ(p[1].normal.z, -1.0f);
  // A diffuse material's albedo is its reflectance (up to the rounding of the mean over
  // points), on both sides.
  for (int side = 0; side < 2; ++side)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[side].reflectance[c], 0.2f * (c + 1), 1e-6f);
  EXPECT_FLOAT_EQ(m.patches->total_area(), 4.0f);
}

TEST(RadiosityPatches, NonPlanarTrianglePairsStayTriangles) {
  Meshed m = mesh(R"(Shape "trianglemesh" "point3 P" [ 0 0 0  1 0 0  1 1 0.5  0 1 0 ]
    "integer indices" [ 0 1 2  0 2 3 ] "bool onesided" true
)");
  const auto& p = m.patches->patches();
  ASSERT_EQ(p.size(), 2u);  // one-sided: no twins
  EXPECT_EQ(p[0].corner_count, 3);
  EXPECT_EQ(p[0].twin, -1);
}

TEST(RadiosityPatches, SpheresAreTessellatedFacingOutwards) {
  Meshed m = mesh("Shape \"sphere\" \"float radius\" 2 \"bool onesided\" true\n", 8);
  const auto& p = m.patches->patches();
  // 8 x 8 cells; the two polar rows are triangles.
  EXPECT_EQ(m.patches->stats().triangles, 16u);
  EXPECT_EQ(m.patches->stats().quads, 48u);
  double area = 0;
  for (const Patch& patch : p) {
    area += patch.area;
    EXPECT_GT(dot(patch.normal, patch.centre()), 0) << "a patch faces inwards";
  }
  // Inscribed in the sphere: a little less than 4 pi r^2.
  EXPECT_LT(area, 16 * kPi);
  EXPECT_GT(area, 0.9 * 16 * kPi);
}

TEST(RadiosityPatches, FlatBilinearPatchesAreOneQuadCurvedOnesAGrid) {
  // pbrt's bilinear patch corners: p00, p10, p01, p11.
  Meshed flat = mesh(R"(Shape "bilinearmesh" "point3 P" [ 0 0 0  2 0 0  0 1 0  2 1 0 ]
    "integer indices" [ 0 1 2 3 ] "bool onesided" true
)", 4);
  ASSERT_EQ(flat.patches->patches().size(), 1u);
  EXPECT_EQ(flat.patches->patches()[0].corner_count, 4);
  EXPECT_FLOAT_EQ(flat.patches->patches()[0].area, 2.0f);
  Meshed curved = mesh(R"(Shape "bilinearmesh" "point3 P" [ 0 0 0  1 0 0  0 1 0  1 1 1 ]
    "integer indices" [ 0 1 2 3 ] "bool onesided" true
)", 4);
  const PatchStats& st = curved.patches->stats();
  EXPECT_EQ(st.quads + st.non_planar, 16u);  // 4 x 4 cells, the twisted ones split in two
  EXPECT_GT(st.non_planar, 0u);
  EXPECT_EQ(st.triangles, 2 * st.non_planar);
}

TEST(RadiosityPatches, InterfacesAreNotMeshedAndEmittersEmitPiL) {
  Meshed m = mesh(R"(AttributeBegin
  Material "interface"
  Shape "trianglemesh" "point3 P" [ 0 0 1  1 0 1  1 1 1 ] "integer indices" [ 0 1 2 ]
AttributeEnd
AreaLightSource "diffuse" "rgb L" [ 2 2 2 ]
Shape "trianglemesh" "point3 P" [ 0 0 0  1 0 0  1 1 0 ] "integer indices" [ 0 1 2 ]
)");
  EXPECT_EQ(m.patches->stats().pass_through, 1u);
  const auto& p = m.patches->patches();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].emission.r, 2 * kPi, 1e-5);  // the front, towards +z
  EXPECT_TRUE(p[1].emission.is_black());        // one-sided emission: the back emits nothing
}

TEST_F(Cli, RadiosityWarnsOnceAboutANonDiffuseMaterial) {
  std::string scene = write("s.pbrt", R"(LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective"
Film "rgb" "integer xresolution" [ 8 ] "integer yresolution" [ 8 ]
Integrator "radiosity" "integer rays" 2000 "integer targetelements" 200
WorldBegin
AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
Shape "trianglemesh" "point3 P" [ -1 -1 3  -1 1 3  1 1 3  1 -1 3 ] "integer indices" [ 0 1 2  0 2 3 ]
Material "coateddiffuse"
Shape "sphere"
)");
  Result r = run("render " + scene + " --quiet -o " + (dir_ / "s.exr").string());
  ASSERT_EQ(r.status, 0) << r.output;
  size_t at = r.output.find("s.pbrt:9:1: warning: radiosity: this shape's material is not "
                            "Lambertian (its lobes: ");
  EXPECT_NE(at, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning", at + 20), std::string::npos) << "warned twice";
}

TEST_F(Cli, RadiosityRefusesAMeshThatWouldNotFit) {
  Result r = run("render " + std::string(ENTROPIC_SOURCE_DIR) +
                 "/scenes/cornell-box/scene.pbrt --integrator radiosity --rays 2000000000 "
                 "--quiet -o " + (dir_ / "x.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("would need about"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

}  // namespace
}  // namespace entropic::test
