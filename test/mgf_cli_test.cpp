// `entropic render scene.mgf` with the MGF camera options, as a user runs it.
#include <gtest/gtest.h>

#include "cli_helpers.h"

namespace entropic::test {
namespace {

// A lit floor: a 2 x 2 m diffuse square under a smaller one-sided emitter facing it.
const char* kLitFloor = R"(m floor =
	rd 0.5
m lamp =
	sides 1
	ed 30
v f1 =
	p -1 -1 0
v f2 =
	p 1 -1 0
v f3 =
	p 1 1 0
v f4 =
	p -1 1 0
m floor
f f1 f2 f3 f4
v l1 =
	p -0.3 -0.3 1
v l2 =
	p -0.3 0.3 1
v l3 =
	p 0.3 0.3 1
v l4 =
	p 0.3 -0.3 1
m lamp
f l1 l2 l3 l4
)";

TEST_F(Cli, RendersAnMgfSceneWithItsCameraOptions) {
  std::string scene = write("floor.mgf", kLitFloor);
  std::string png = (dir_ / "floor.png").string();
  Result r = run("render " + scene + " --lookat 0 -3 2  0 0 0  0 0 1 --fov 50 --resolution 16 16" +
                 " --spp 4 --quiet --outfile " + png);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(png));
  EXPECT_NE(r.output.find("16x16 px"), std::string::npos) << r.output;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The options reach the importer through `convert` too: the camera as given, and a sphere of
// 2 divisions per quarter circle, 2*2 bands of 4*2 segments less one triangle per polar quad:
// 16*2^2 - 8*2 = 48 triangles.
TEST_F(Cli, ConvertPassesTheCameraAndDivisionsToTheImporter) {
  std::string scene = write("ball.mgf", "v c =\n\tp 0 0 0\nsph c 1\n");
  std::string out = (dir_ / "ball.pbrt").string();
  Result r = run("convert " + scene + " -o " + out +
                 " --mgf-divisions 2 --lookat 0 -3 2  0 0 0  0 0 1 --fov 30");
  ASSERT_EQ(r.status, 0) << r.output;
  std::string pbrt = read_text(out);
  EXPECT_NE(pbrt.find("LookAt 0 -3 2  0 0 0  0 0 1"), std::string::npos) << pbrt;
  EXPECT_NE(pbrt.find("\"float fov\" [ 30 ]"), std::string::npos) << pbrt;
  EXPECT_NE(read_text(dir_ / "ball-0.ply").find("element face 48\n"), std::string::npos);
}

// A failed conversion leaves the files of the last good one as they were, and no temporary
// files; a good one replaces them and removes meshes the new scene no longer has.
TEST_F(Cli, ConvertWritesUnderTemporaryNames) {
  std::string two = write("two.mgf", std::string(kLitFloor) + "m other =\n\trd .2\nf f1 l1 l2\n");
  std::string out = (dir_ / "scene.pbrt").string();
  ASSERT_EQ(run("convert " + two + " -o " + out).status, 0);
  std::string pbrt = read_text(out), ply = read_text(dir_ / "scene-2.ply");
  ASSERT_FALSE(ply.empty());
  std::string bad = write("bad.mgf", std::string(kLitFloor) + "sides 3\n");
  Result r = run("convert " + bad + " -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.mgf:26: error: 'sides' must be 1 or 2, found 3"), std::string::npos)
      << r.output;
  EXPECT_EQ(read_text(out), pbrt);
  EXPECT_EQ(read_text(dir_ / "scene-2.ply"), ply);
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  std::string one = write("one.mgf", kLitFloor);
  ASSERT_EQ(run("convert " + one + " -o " + out).status, 0);
  EXPECT_TRUE(fs::exists(dir_ / "scene-1.ply"));
  EXPECT_FALSE(fs::exists(dir_ / "scene-2.ply"));
}

// Unknown entities are skipped with a warning, or with --mgf-strict fail the render.
TEST_F(Cli, MgfStrictMakesUnknownEntitiesErrors) {
  std::string scene = write("stray.mgf", std::string(kLitFloor) + "/usr/people/lib/table.rad\n");
  std::string args = " --lookat 0 -3 2  0 0 0  0 0 1 --resolution 4 4 --spp 1 --quiet -o " +
                     (dir_ / "stray.exr").string();
  Result tolerant = run("render " + scene + args);
  EXPECT_EQ(tolerant.status, 0) << tolerant.output;
  EXPECT_NE(tolerant.output.find("stray.mgf:26: warning: unknown MGF entity "
                                 "'/usr/people/lib/table.rad' ignored; 1 line with unknown "
                                 "entities in all"),
            std::string::npos)
      << tolerant.output;
  Result strict = run("render " + scene + args + " --mgf-strict");
  EXPECT_EQ(strict.status, 1);
  EXPECT_NE(strict.output.find("stray.mgf:26: error: unknown MGF entity"), std::string::npos)
      << strict.output;
}

// CLI11 reports the count; it exits with its own status for argument mismatches (114), not 1.
TEST_F(Cli, LookAtNeedsNineNumbers) {
  std::string scene = write("floor.mgf", kLitFloor);
  Result r = run("render " + scene + " --lookat 0 -3 2 --resolution 16 16 --quiet");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--lookat: At least 9 required but received 3"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "floor.exr"));
}

}  // namespace
}  // namespace entropic::test
