// MGF transmission end to end: a pane of glass in front of an emitter lets through what its
// ts says, and the converted scene (a mix of named materials) renders the same.
#include <gtest/gtest.h>

#include <fstream>

#include "core/math.h"
#include "mgf/mgf_color.h"
#include "render_helpers.h"

namespace entropic {
namespace {

// A one-sided grey emitter at y = 5 facing the camera at the origin, and a pane (ts .94,
// rs .04) at y = 3 between them, both 2 m wide: the camera looks down +y through the pane.
const char* kPane =
    "m lamp =\n\tsides 1\n\ted 1000\n"
    "v a =\n\tp -1 5 -1\nv b =\n\tp -1 5 1\nv c =\n\tp 1 5 1\nv d =\n\tp 1 5 -1\nf a d c b\n"
    "m glass =\n\tts .94 0\n\trs .04 0\n"
    "v e =\n\tp -1 3 -1\nv f =\n\tp 1 3 -1\nv g =\n\tp 1 3 1\nv h =\n\tp -1 3 1\nf e f g h\n";

const char* kView =
    "Scale -1 1 1\nLookAt 0 0 0  0 5 0  0 0 1\nCamera \"perspective\" \"float fov\" [ 10 ]\n"
    "Film \"rgb\" \"integer xresolution\" [ 3 ] \"integer yresolution\" [ 3 ]\n"
    "Sampler \"independent\"\nWorldBegin\nInclude \"pane.mgf\"\n";

TEST(MgfTransmission, APaneLetsThroughItsTransmittance) {
  std::filesystem::path dir = test::scratch_dir("entropic-mgf-pane");
  std::ofstream(dir / "pane.mgf") << kPane;
  std::ofstream(dir / "view.pbrt") << kView;
  // Near normal incidence the pane transmits ts = .94 of the lamp's L = ed / (pi 183.07);
  // 1024 samples of a 6%-Bernoulli loss: a standard error of 0.8%.
  Image image = test::render_file((dir / "view.pbrt").string(), 3, 3, 1024);
  double lamp = 1000 / (kPi * 183.07);
  EXPECT_NEAR(image.at(1, 1, 1) / lamp, 0.94, 0.03);
  std::string converted = (dir / "converted.pbrt").string();
  test::convert_scene((dir / "view.pbrt").string(), converted);
  EXPECT_TRUE(test::images_identical(test::render_file(converted, 3, 3, 64),
                                     test::render_file((dir / "view.pbrt").string(), 3, 3, 64)));
  std::filesystem::remove_all(dir);
}

// The same pane tinted green (ts colour cxy .31 .36): each channel lets through ts times the
// colour scaled to a largest channel of 1 (green), and the converted scene (the tint
// extension) renders the same.
TEST(MgfTransmission, ATintedPaneLetsThroughItsColour) {
  std::filesystem::path dir = test::scratch_dir("entropic-mgf-tinted-pane");
  std::string pane = kPane;
  pane.replace(pane.find("\tts .94 0"), 9, "\tc\n\tcxy .31 .36\n\tts .94 0");
  std::ofstream(dir / "pane.mgf") << pane;
  std::ofstream(dir / "view.pbrt") << kView;
  Image image = test::render_file((dir / "view.pbrt").string(), 3, 3, 1024);
  double lamp = 1000 / (kPi * 183.07);
  RGB tint = mgf_color_to_rgb(mgf_color_from_xy(0.31, 0.36), 1);
  tint = tint / tint.g;
  ASSERT_LT(tint.r, 0.95f);  // visibly green: the test tells a tint from none
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(image.at(1, 1, c) / (lamp * tint[c]), 0.94, 0.03) << "channel " << c;
  std::string converted = (dir / "converted.pbrt").string();
  test::convert_scene((dir / "view.pbrt").string(), converted);
  EXPECT_TRUE(test::images_identical(test::render_file(converted, 3, 3, 64),
                                     test::render_file((dir / "view.pbrt").string(), 3, 3, 64)));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace entropic
