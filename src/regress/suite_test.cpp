#include "regress/suite.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace entropic {
namespace {

namespace fs = std::filesystem;

class SuiteFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("entropic-suite-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) {
    const fs::path path = dir_ / "suite.toml";
    std::ofstream(path) << text;
    return path.string();
  }
  // The message read_suite throws for `text`, with the file's folder replaced by "DIR/".
  std::string error(const std::string& text) {
    try {
      read_suite(write(text));
    } catch (const SceneError& e) {
      std::string message = e.what();
      const std::string folder = dir_.string() + "/";
      for (size_t p; (p = message.find(folder)) != std::string::npos;)
        message.replace(p, folder.size(), "DIR/");
      return message;
    }
    return "no error";
  }
  fs::path dir_;
};

constexpr const char* kCase = R"(
[[case]]
name = "a"
scene = "a.pbrt"
reference = "a.exr"
)";

TEST_F(SuiteFile, DefaultsApplyToEveryCaseAndCasesOverrideThem) {
  const Suite suite = read_suite(write(R"(# defaults
spp = 16
resolution = [32, 24]
seeds = [0, 1]
params = { "integer maxdepth" = 5, "string base" = "halton" }
bounds = { psnr_p_min = 30, mean_bias_max = 0.02 }
reference_render = { spp = 1024, seed = 7 }

[[case]]
name = "plain"
scene = "scenes/box.pbrt"
reference = "refs/box.exr"

[[case]]
name = "adaptive.cs-sqrt"
scene = "/abs/box.pbrt"
reference = "refs/box.exr"
sampler = "adaptive"
criterion = "cs-sqrt"
targetspp = 24.5
seed = 3
params = { "integer maxdepth" = 8, "rgb L" = [1, 0.5, 2], "bool b" = true }
bounds = { psnr_p_min = 28, rmse_p_max = 6 }
reference_render = { params = { "integer maxdepth" = 100 }, diffuse_only = true }
integrator = "radiosity"
oracle = "mi"
solver = "galerkin"
lines = 10
rays = 5000
targetelements = 300
epsilon = 0.5
threshold = 0.01
scheme = "tree"
)"));
  ASSERT_EQ(suite.cases.size(), 2u);
  const SuiteCase& a = suite.cases[0];
  EXPECT_EQ(a.name, "plain");
  EXPECT_EQ(a.scene, (dir_ / "scenes/box.pbrt").string());
  EXPECT_EQ(a.reference, (dir_ / "refs/box.exr").string());
  EXPECT_EQ(a.line, 9);
  EXPECT_EQ(a.overrides.spp, 16);
  EXPECT_EQ(a.overrides.resolution, (std::array<int, 2>{32, 24}));
  EXPECT_EQ(a.seeds, (std::vector<int>{0, 1}));
  ASSERT_EQ(a.overrides.params.size(), 2u);
  EXPECT_EQ(a.overrides.params[0].declaration, "integer maxdepth");
  EXPECT_EQ(a.overrides.params[0].values, std::vector<std::string>{"5"});
  EXPECT_EQ(a.overrides.params[1].values, std::vector<std::string>{"halton"});
  EXPECT_EQ(a.bounds.psnr_p_min, 30);
  EXPECT_EQ(a.bounds.mean_bias_max, 0.02);
  EXPECT_FALSE(a.bounds.rmse_p_max);
  // The reference takes the case's resolution, and only the reference_render settings.
  EXPECT_EQ(a.reference_overrides.spp, 1024);
  EXPECT_EQ(a.reference_overrides.seed, 7);
  EXPECT_EQ(a.reference_overrides.resolution, (std::array<int, 2>{32, 24}));
  EXPECT_TRUE(a.reference_overrides.params.empty());

  const SuiteCase& b = suite.cases[1];
  EXPECT_EQ(b.scene, "/abs/box.pbrt");
  EXPECT_EQ(b.line, 14);
  EXPECT_EQ(b.seeds, std::vector<int>{3});
  EXPECT_EQ(b.overrides.sampler, "adaptive");
  EXPECT_EQ(b.overrides.criterion, "cs-sqrt");
  EXPECT_EQ(b.overrides.scheme, "tree");
  EXPECT_EQ(b.overrides.targetspp, 24.5f);
  EXPECT_EQ(b.overrides.threshold, 0.01f);
  EXPECT_EQ(b.overrides.integrator, "radiosity");
  EXPECT_EQ(b.overrides.oracle, "mi");
  EXPECT_EQ(b.overrides.solver, "galerkin");
  EXPECT_EQ(b.overrides.lines, 10);
  EXPECT_EQ(b.overrides.rays, 5000);
  EXPECT_EQ(b.overrides.targetelements, 300);
  EXPECT_EQ(b.overrides.epsilon, 0.5f);
  // params merge by name: maxdepth replaced, base kept, the case's added (TOML tables are
  // unordered; toml++ gives their keys sorted).
  ASSERT_EQ(b.overrides.params.size(), 4u);
  EXPECT_EQ(b.overrides.params[0].declaration, "string base");
  EXPECT_EQ(b.overrides.params[1].declaration, "bool b");
  EXPECT_EQ(b.overrides.params[1].values, std::vector<std::string>{"true"});
  EXPECT_EQ(b.overrides.params[2].declaration, "integer maxdepth");
  EXPECT_EQ(b.overrides.params[2].values, std::vector<std::string>{"8"});
  EXPECT_EQ(b.overrides.params[3].values, (std::vector<std::string>{"1", "0.5", "2"}));
  // bounds merge by name too.
  EXPECT_EQ(b.bounds.psnr_p_min, 28);
  EXPECT_EQ(b.bounds.rmse_p_max, 6);
  EXPECT_EQ(b.bounds.mean_bias_max, 0.02);
  EXPECT_EQ(b.reference_overrides.spp, 1024);
  EXPECT_TRUE(b.reference_overrides.diffuse_only);
  ASSERT_EQ(b.reference_overrides.params.size(), 1u);
  EXPECT_EQ(b.reference_overrides.params[0].values, std::vector<std::string>{"100"});
}

TEST_F(SuiteFile, ErrorsNameTheirLine) {
  EXPECT_EQ(error("spp = 4\nspp = 5\n" + std::string(kCase)).substr(0, 22),
            "DIR/suite.toml:2: erro");
  EXPECT_EQ(error("spp = [4,\n"), "DIR/suite.toml:1: error: Error while parsing array: "
                                  "encountered end-of-file");
  EXPECT_EQ(error("sp = 4\n" + std::string(kCase)),
            "DIR/suite.toml:1: error: unknown key 'sp' for the suite's defaults; valid keys: "
            "case, spp, seed, seeds, resolution, sampler, criterion, scheme, threshold, "
            "targetspp, integrator, solver, oracle, lines, rays, epsilon, targetelements, "
            "diffuse_only, params, bounds, reference_render");
  EXPECT_EQ(error(std::string(kCase) + "scen = \"x\"\n"),
            "DIR/suite.toml:6: error: unknown key 'scen' for a case; valid keys: name, scene, "
            "reference, spp, seed, seeds, resolution, sampler, criterion, scheme, threshold, "
            "targetspp, integrator, solver, oracle, lines, rays, epsilon, targetelements, "
            "diffuse_only, params, bounds, reference_render");
  EXPECT_EQ(error(std::string(kCase) + "spp = \"many\"\n"),
            "DIR/suite.toml:6: error: 'spp' must be an integer");
  EXPECT_EQ(error(std::string(kCase) + "spp = 0\n"),
            "DIR/suite.toml:6: error: 'spp' must be from 1 to 2147483647, got 0");
  EXPECT_EQ(error(std::string(kCase) + "resolution = [8]\n"),
            "DIR/suite.toml:6: error: 'resolution' must be [width, height]");
  EXPECT_EQ(error(std::string(kCase) + "seeds = []\n"),
            "DIR/suite.toml:6: error: 'seeds' must be a non-empty array of integers");
  EXPECT_EQ(error(std::string(kCase) + "bounds = { psnr_min = 3 }\n"),
            "DIR/suite.toml:6: error: unknown bound 'psnr_min'; valid bounds: psnr_p_min, "
            "rmse_p_max, mse_relative_max, mean_bias_max");
  EXPECT_EQ(error(std::string(kCase) + "bounds = { rmse_p_max = -1 }\n"),
            "DIR/suite.toml:6: error: bound 'rmse_p_max' must be at least 0, got -1");
  EXPECT_EQ(error(std::string(kCase) + "reference_render = { bounds = 1 }\n"),
            "DIR/suite.toml:6: error: unknown key 'bounds' in reference_render; valid keys: spp, "
            "seed, resolution, sampler, criterion, scheme, threshold, targetspp, integrator, "
            "solver, oracle, lines, rays, epsilon, targetelements, diffuse_only, params");
  EXPECT_EQ(error(std::string(kCase) + "params = { \"integer x\" = { a = 1 } }\n"),
            "DIR/suite.toml:6: error: a parameter value must be a string, number, boolean or "
            "an array of them");
  EXPECT_EQ(error(std::string(kCase) + "diffuse_only = 1\n"),
            "DIR/suite.toml:6: error: 'diffuse_only' must be true or false");
}

TEST_F(SuiteFile, CasesNeedANameASceneAndAReference) {
  EXPECT_EQ(error("spp = 4\n"), "DIR/suite.toml:1: error: the suite has no cases (add a [[case]] "
                                "table with name, scene and reference)");
  EXPECT_EQ(error("case = 3\n"), "DIR/suite.toml:1: error: 'case' must be an array of tables: "
                                 "write each case as [[case]]");
  EXPECT_EQ(error("\n[[case]]\nscene = \"a\"\nreference = \"b\"\n"),
            "DIR/suite.toml:2: error: this case has no name");
  EXPECT_EQ(error("\n\n[[case]]\nname = \"a\"\nreference = \"b\"\n"),
            "DIR/suite.toml:3: error: case 'a' has no scene");
  EXPECT_EQ(error("[[case]]\nname = \"a\"\nscene = \"b\"\n"),
            "DIR/suite.toml:1: error: case 'a' has no reference");
  EXPECT_EQ(error(std::string(kCase) + kCase), "DIR/suite.toml:7: error: a second case named 'a'");
  EXPECT_EQ(error("[[case]]\nname = \"a b\"\n"),
            "DIR/suite.toml:2: error: case name 'a b' must be letters, digits, '.', '_' or '-' "
            "(it names the report's files)");
}

TEST_F(SuiteFile, MissingFile) {
  try {
    read_suite((dir_ / "none.toml").string());
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "<command line>: error: cannot read suite file '" + (dir_ / "none.toml").string() +
                                         "': No such file or directory");
  }
}

}  // namespace
}  // namespace entropic
