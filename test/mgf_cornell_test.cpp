// The MGF Cornell box against the pbrt one, and MGF -> pbrt (convert) -> image against
// MGF -> image.
#include <gtest/gtest.h>

#include <filesystem>

#include "image/metrics.h"
#include "render_helpers.h"

namespace entropic {
namespace {

const std::string kDir = std::string(ENTROPIC_SOURCE_DIR) + "/scenes/cornell-box/";

Image render_file(const std::string& path) { return test::render_file(path, 64, 64, 64); }

// Same geometry, colours (to float precision) and light; the images differ by sampling noise
// only (the meshes are grouped differently, so sample sequences decorrelate): measured
// PSNRp 33.1 dB at 64x64 and 64 spp, rising to 39.4 dB at 256 spp.
TEST(MgfCornell, MatchesThePbrtCornellBox) {
  Image pbrt = render_file(kDir + "scene.pbrt");
  Image mgf = render_file(kDir + "scene-mgf.pbrt");
  EXPECT_GT(compare_images(pbrt, mgf).psnr_p, 31.0);
}

TEST(MgfCornell, ConvertedSceneRendersIdentically) {
  std::filesystem::path dir = test::scratch_dir("entropic-mgf-convert");
  std::string out = (dir / "cornell.pbrt").string();
  test::convert_scene(kDir + "scene-mgf.pbrt", out);
  EXPECT_TRUE(test::images_identical(render_file(kDir + "scene-mgf.pbrt"), render_file(out)));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace entropic
