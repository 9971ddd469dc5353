// Every material is created when the scene loads, used or not (as pbrt-v4 does), so an error
// in one that no shape uses is still reported, at its directive.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_helpers.h"

namespace entropic {
namespace {

void expect_error(const std::string& extra, const std::string& message) {
  std::filesystem::path dir = test::scratch_dir("entropic-unused-material");
  // kSphereScene has seven lines; `extra` starts on line 8, after the sphere.
  std::ofstream(dir / "scene.pbrt") << test::kSphereScene << extra;
  test::Result r = test::run_in(dir.string(), "render scene.pbrt --outfile out.exr");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.exr"));
  std::filesystem::remove_all(dir);
}

TEST(UnusedMaterial, AnUnusedNamedMaterialIsStillChecked) {
  expect_error("MakeNamedMaterial \"spare\" \"string type\" \"plastic\"\n",
               "scene.pbrt:8:1: error: unknown material 'plastic'; available: ");
}

TEST(UnusedMaterial, AMaterialNoShapeFollowsIsStillChecked) {
  expect_error("Material \"diffuse\" \"float roughness\" 0.5\n",
               "scene.pbrt:8:20: error: unknown parameter 'roughness' for material 'diffuse'");
}

}  // namespace
}  // namespace entropic
