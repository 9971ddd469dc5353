// The entropic executable as a user runs it: exit codes, messages, files written.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using entropic::test::Cli;
using entropic::test::Result;
using entropic::test::kSphereScene;
using entropic::test::run;


TEST_F(Cli, RendersToEveryRequestedFileAndPrintsASummary) {
  std::string scene = write("s.pbrt", kSphereScene);
  std::string exr = (dir_ / "out.exr").string(), png = (dir_ / "out.png").string();
  Result r = run("render " + scene + " --outfile " + exr + " --outfile " + png);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(exr));
  EXPECT_TRUE(fs::exists(png));
  EXPECT_NE(r.output.find("16x16 px, 4 spp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("samples/s"), std::string::npos) << r.output;
}

TEST_F(Cli, SceneWithoutSubcommandRendersToo) {
  std::string scene = write("s.pbrt", kSphereScene);
  Result r = run(scene + " --quiet --outfile " + (dir_ / "a.exr").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "a.exr"));
}

// A scene with nothing in its world renders (black, as pbrt-v4 would) but says why.
TEST_F(Cli, EmptySceneWarnsThatTheImageWillBeBlack) {
  std::string text = kSphereScene;
  text.erase(text.find("LightSource"));
  std::string scene = write("empty.pbrt", text);
  Result r = run("render " + scene + " --quiet --outfile " + (dir_ / "e.exr").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(scene + ":5:1: warning: the scene has no shapes and no lights: the "
                                  "image will be black"),
            std::string::npos)
      << r.output;
  r = run("render " + write("lit.pbrt", kSphereScene) + " --quiet --outfile " +
          (dir_ / "l.exr").string());
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownPluginIsAnErrorWithLocationAndChoices) {
  std::string scene = write("bad.pbrt", std::string(kSphereScene) + "Shape \"spere\"\n");
  Result r = run("render " + scene + " --outfile " + (dir_ / "bad.exr").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(scene + ":8:1: error: unknown shape 'spere'; available: "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("sphere"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "bad.exr"));
}

TEST_F(Cli, UnusedParameterIsAnError) {
  std::string text = kSphereScene;
  text.replace(text.find("Shape \"sphere\""), 14, "Shape \"sphere\" \"float radiuss\" [ 2 ]");
  std::string scene = write("bad.pbrt", text);
  Result r = run("render " + scene);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(scene + ":7:16: error: unknown parameter 'radiuss' for shape 'sphere'"),
            std::string::npos)
      << r.output;
}

TEST_F(Cli, MissingSceneFileIsAnError) {
  Result r = run("render " + (dir_ / "nope.pbrt").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("nope.pbrt"), std::string::npos) << r.output;
}

TEST_F(Cli, ListPluginsShowsEveryKindWithParameters) {
  Result r = run("--list-plugins");
  ASSERT_EQ(r.status, 0);
  for (const char* s : {"shape:", "sphere", "material:", "coateddiffuse", "sampler:", "sobol",
                        "integrator:", "path", "ambientocclusion", "\"integer maxdepth\" = 5",
                        "filter:", "mitchell", "light:", "infinite", "camera:", "perspective",
                        "oracle:", "  mi  ", "\"float alpha\" = 1", "\"integer points\" = 10"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

TEST_F(Cli, DiffOfAnImageWithItselfHasInfinitePsnr) {
  std::string scene = write("s.pbrt", kSphereScene);
  std::string exr = (dir_ / "out.exr").string();
  ASSERT_EQ(run("render " + scene + " --quiet --outfile " + exr).status, 0);
  Result r = run("diff " + exr + " " + exr);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("PSNRp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("inf"), std::string::npos) << r.output;
}

}  // namespace
