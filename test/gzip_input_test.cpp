// gzip-compressed scene and PLY files (pbrt-v4 reads both): test/data/gzip holds a scene
// and its twin made with `gzip -n -9`, which must render bitwise alike; a damaged .gz is an
// error that names the file and the damage.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_helpers.h"
#include "render_helpers.h"

namespace entropic {
namespace {

const std::string kDir = std::string(ENTROPIC_SOURCE_DIR) + "/test/data/gzip/";

TEST(GzipInput, ACompressedSceneAndMeshRenderAsTheOriginals) {
  Image plain = test::render_file(kDir + "scene.pbrt", 16, 16, 4);
  Image compressed = test::render_file(kDir + "scene.pbrt.gz", 16, 16, 4);
  EXPECT_TRUE(test::images_identical(plain, compressed));
  EXPECT_GT(test::mean_rgb(plain).r, 0.1f);  // the quad is in view, lit
}

TEST(GzipInput, ATruncatedFileIsAnErrorAtItsInclude) {
  std::filesystem::path dir = test::scratch_dir("entropic-gzip");
  std::ifstream in(kDir + "quad.ply.gz", std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "cut.ply.gz", std::ios::binary) << data.substr(0, data.size() / 2);
  std::ofstream(dir / "scene.pbrt") << test::kSphereScene
                                    << "Shape \"plymesh\" \"string filename\" \"cut.ply.gz\"\n";
  test::Result r = test::run_in(dir.string(), "render scene.pbrt --outfile out.exr");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cut.ply.gz: cannot read PLY file: its gzip data is truncated"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.exr"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace entropic
