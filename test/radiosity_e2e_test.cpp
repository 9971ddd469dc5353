// The radiosity integrator end to end: against entropic's own path tracer on the all-diffuse
// Cornell box, bitwise determinism across thread counts, and the command line (mesh export,
// mesh picture, flags and errors).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <fstream>

#include "cli_helpers.h"
#include "image/metrics.h"
#include "render_helpers.h"

namespace entropic::test {
namespace {

const std::string kCornell = std::string(ENTROPIC_SOURCE_DIR) + "/scenes/cornell-box/";

SceneDescription cornell_radiosity(int size, int spp, bool final_gather = false) {
  SceneDescription d = read_file_at(kCornell + "scene.pbrt", size, size, spp);
  d.integrator.name = "radiosity";
  d.integrator.params = ParamDict();
  d.integrator.params.set_int("targetelements", 3000);
  d.integrator.params.set_int("rays", 450000);
  if (final_gather) d.integrator.params.set(Parameter{ParamType::Bool, "finalgather", {}, {}, {true}, {}});
  return d;
}

// diffuse-reference.exr: the path tracer at maxdepth 100 and 1024 spp (scenes/README.md), so
// that it sums the bounces radiosity sums. Measured over seeds 0-2: Gouraud 33.6-33.8 dB
// PSNRp, final gather 38.9 dB; the bounds are 1.5 dB below, so a bias of a few percent fails.
TEST(Radiosity, CornellBoxMatchesThePathTracer) {
  Image reference = read_image(kCornell + "diffuse-reference.exr");
  ImageMetrics gouraud = compare_images(reference, render_description(cornell_radiosity(128, 16)));
  EXPECT_GT(gouraud.psnr_p, 32.0) << "RMSEp " << gouraud.rmse_p;
  ImageMetrics gather = compare_images(reference, render_description(cornell_radiosity(128, 16, true)));
  EXPECT_GT(gather.psnr_p, 37.5) << "RMSEp " << gather.rmse_p;
}

Image cornell_with_threads(int threads) {
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, size_t(threads));
  return render_description(cornell_radiosity(32, 2));
}

SceneDescription cornell_with_solver(const std::string& solver) {
  SceneDescription d = read_file_at(kCornell + "scene.pbrt", 32, 32, 4);
  d.integrator.name = "radiosity";
  d.integrator.params = ParamDict();
  d.integrator.params.set_string("solver", solver);
  d.integrator.params.set_int("targetelements", 2000);
  return d;
}

// Both solvers solve the same radiosity equation, so the images' means agree. Measured: the
// Galerkin image is 2.3-3.1% darker per channel at 2000 elements, partly from the cluster
// approximation (a cluster spreads what it receives over all its patches, so the faces inside
// the blocks get light that rays never bring there); the bound adds the stochastic solver's
// unshot rest.
TEST(Radiosity, GalerkinAndStochasticRenderTheCornellBoxAlike) {
  RGB galerkin = mean_rgb(render_description(cornell_with_solver("galerkin")));
  RGB stochastic = mean_rgb(render_description(cornell_with_solver("stochastic")));
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(stochastic[c], 0.01f) << c;
    EXPECT_NEAR(galerkin[c], stochastic[c], 0.06f * stochastic[c]) << c;
  }
}

TEST(Radiosity, UnknownSolverNamesTheValidOnes) {
  try {
    build_scene(cornell_with_solver("jacobi"));
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.message(), "unknown radiosity solver 'jacobi'; valid: stochastic, galerkin");
  }
}

TEST(Radiosity, OneAndTwoThreadsGiveBitwiseIdenticalImages) {
  EXPECT_TRUE(images_identical(cornell_with_threads(1), cornell_with_threads(2)));
}

// The number after `element face ` in a PLY header.
long ply_faces(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line) && line != "end_header")
    if (line.rfind("element face ", 0) == 0) return std::stol(line.substr(13));
  return -1;
}

TEST_F(Cli, RadiosityWritesTheMeshAndItsPicture) {
  std::string out = (dir_ / "box.png").string(), ply = (dir_ / "box.ply").string();
  Result r = run("render " + kCornell + "scene.pbrt --integrator radiosity --targetelements 800 "
                 "--rays 60000 --resolution 32 32 --spp 1 --maps --stats --quiet -o " + out +
                 " --export-mesh " + ply);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "box.mesh.png"));
  EXPECT_NEAR(double(ply_faces(ply)), 800, 24) << r.output;
  EXPECT_NE(r.output.find("radiosity stochastic + tp: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("form-factor rays"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("peak memory"), std::string::npos) << r.output;
}

TEST_F(Cli, RadiosityFlagsNeedTheRadiosityIntegrator) {
  Result r = run("render " + kCornell + "scene.pbrt --oracle tp --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--oracle sets a parameter of the radiosity integrator"),
            std::string::npos) << r.output;
  r = run("render " + kCornell + "scene.pbrt --export-mesh x.ply --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--export-mesh needs"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownOracleListsTheValidOnes) {
  std::string scene = write("s.pbrt", std::string(kSphereScene).replace(
      std::string(kSphereScene).find("WorldBegin"), 10,
      "Integrator \"radiosity\" \"string oracle\" \"tpp\"\nWorldBegin"));
  Result r = run("render " + scene + " --quiet");
  EXPECT_EQ(r.status, 1);
  size_t at = r.output.find("s.pbrt:5:24: error: unknown oracle 'tpp'; available: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tp", at + 50), std::string::npos) << r.output;
}

TEST_F(Cli, RadiosityRejectsLightsItCannotShoot) {
  // kSphereScene is lit by an infinite light.
  std::string scene = write("s.pbrt", std::string(kSphereScene).replace(
      std::string(kSphereScene).find("WorldBegin"), 10, "Integrator \"radiosity\"\nWorldBegin"));
  Result r = run("render " + scene + " --quiet -o " + (dir_ / "s.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("s.pbrt:5:1: error: the radiosity integrator supports area lights"),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
}

TEST_F(Cli, RadiosityWithoutEmittersWarnsAndRendersBlack) {
  std::string scene = write("s.pbrt", R"(LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective"
Film "rgb" "integer xresolution" [ 8 ] "integer yresolution" [ 8 ]
Integrator "radiosity"
WorldBegin
Shape "sphere"
)");
  Result r = run("render " + scene + " --quiet -o " + (dir_ / "s.exr").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: radiosity: the scene has no emitting surfaces"),
            std::string::npos) << r.output;
  Image image = read_image((dir_ / "s.exr").string());
  for (float v : image.data()) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace entropic::test
