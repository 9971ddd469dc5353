// The radiosity integrator end to end on the Cornell box: both solvers through the scene
// description, and the solver parameter's check.
#include <gtest/gtest.h>

#include "render_helpers.h"

namespace entropic {
namespace {

const std::string kScene = std::string(ENTROPIC_SOURCE_DIR) + "/scenes/cornell-box/scene.pbrt";

SceneDescription cornell_radiosity(const std::string& solver) {
  SceneDescription d = test::read_file_at(kScene, 32, 32, 4);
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
// unshot rest (about 1%).
TEST(RadiosityIntegrator, GalerkinAndStochasticRenderTheCornellBoxAlike) {
  RGB galerkin = test::mean_rgb(test::render_description(cornell_radiosity("galerkin")));
  RGB stochastic = test::mean_rgb(test::render_description(cornell_radiosity("stochastic")));
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(stochastic[c], 0.01f) << c;
    EXPECT_NEAR(galerkin[c], stochastic[c], 0.06f * stochastic[c]) << c;
  }
}

TEST(RadiosityIntegrator, UnknownSolverNamesTheValidOnes) {
  SceneDescription d = cornell_radiosity("jacobi");
  try {
    build_scene(d);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.message(), "unknown radiosity solver 'jacobi'; valid: stochastic, galerkin");
  }
}

}  // namespace
}  // namespace entropic
