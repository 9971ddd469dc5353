// "imagemap" on small images the test writes (through image/image.h).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "core/test_params.h"
#include "image/image.h"
#include "textures/image_cache.h"
#include "textures/texture.h"

namespace entropic {
namespace {

class ImageMap : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("entropic_imagemap_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    // 2 x 2, row 0 on top: red, green / blue, white (linear values).
    Image image = Image::rgb(2, 2);
    image.set_rgb(0, 0, RGB(1, 0, 0));
    image.set_rgb(1, 0, RGB(0, 1, 0));
    image.set_rgb(0, 1, RGB(0, 0, 1));
    image.set_rgb(1, 1, RGB(1, 1, 1));
    write_image((dir_ / "quad.exr").string(), image);
    // An 8-bit file whose stored values are exactly 51/255 = 0.2 and 204/255 = 0.8.
    Image grey = Image::rgb(2, 1);
    grey.set_rgb(0, 0, RGB(srgb_decode(0.2f)));
    grey.set_rgb(1, 0, RGB(srgb_decode(0.8f)));
    write_image((dir_ / "grey.png").string(), grey);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::shared_ptr<const Texture> make(std::vector<Parameter> params,
                                      TextureType type = TextureType::Spectrum) {
    TextureContext ctx;
    ctx.type = type;
    ctx.search_directory = dir_.string();
    return texture_registry().create("imagemap", ParamDict(std::move(params), test_loc(1)), ctx,
                                     test_loc(1));
  }
  static TextureEvalContext at(float s, float t) { return {{}, {0, 0, 1}, {s, t}}; }

  std::filesystem::path dir_;
};

void expect_rgb_near(const RGB& a, const RGB& b) {
  EXPECT_NEAR(a.r, b.r, 1e-5f);
  EXPECT_NEAR(a.g, b.g, 1e-5f);
  EXPECT_NEAR(a.b, b.b, 1e-5f);
}

TEST_F(ImageMap, BilinearBetweenTexelCentres) {
  auto tex = make({string_param("filename", "quad.exr")});
  // t = 0 is the bottom row (blue, white); texel centres at s, t = 0.25, 0.75.
  expect_rgb_near(tex->evaluate(at(0.25f, 0.25f)), RGB(0, 0, 1));
  expect_rgb_near(tex->evaluate(at(0.75f, 0.75f)), RGB(0, 1, 0));
  expect_rgb_near(tex->evaluate(at(0.5f, 0.25f)), RGB(0.5f, 0.5f, 1));   // blue-white
  expect_rgb_near(tex->evaluate(at(0.5f, 0.5f)), RGB(0.5f, 0.5f, 0.5f));  // all four
  // Repeat wraps: at s = 0 the left and right columns blend.
  expect_rgb_near(tex->evaluate(at(0.0f, 0.75f)), RGB(0.5f, 0.5f, 0));
}

TEST_F(ImageMap, PointFilterWrapModesScaleAndInvert) {
  auto point = make({string_param("filename", "quad.exr"), string_param("filter", "point")});
  expect_rgb_near(point->evaluate(at(0.6f, 0.9f)), RGB(0, 1, 0));
  expect_rgb_near(point->evaluate(at(1.6f, -0.9f)), RGB(1, 1, 1));  // repeat: (0.6, 0.1)
  auto black = make({string_param("filename", "quad.exr"), string_param("wrap", "black")});
  expect_rgb_near(black->evaluate(at(0.0f, 0.75f)), RGB(0.5f, 0, 0));  // half outside
  auto clamp = make({string_param("filename", "quad.exr"), string_param("wrap", "clamp")});
  expect_rgb_near(clamp->evaluate(at(-3.0f, 0.75f)), RGB(1, 0, 0));
  auto inverted = make({string_param("filename", "quad.exr"), float_param("scale", 0.5),
                        bool_param("invert", true)});
  expect_rgb_near(inverted->evaluate(at(0.25f, 0.75f)), RGB(0.5f, 1, 1));
  // Float textures read the first channel.
  auto red = make({string_param("filename", "quad.exr")}, TextureType::Float);
  EXPECT_NEAR(red->evaluate_float(at(0.25f, 0.5f)), 0.5f, 1e-5f);
}

TEST_F(ImageMap, EncodingsOfIntegerFiles) {
  auto srgb = make({string_param("filename", "grey.png"), string_param("filter", "point")});
  EXPECT_NEAR(srgb->evaluate(at(0.25f, 0.5f)).g, srgb_decode(0.2f), 1e-4f);
  auto linear = make({string_param("filename", "grey.png"), string_param("filter", "point"),
                      string_param("encoding", "linear")});
  EXPECT_NEAR(linear->evaluate(at(0.25f, 0.5f)).g, 0.2f, 1e-4f);
  EXPECT_NEAR(linear->evaluate(at(0.75f, 0.5f)).g, 0.8f, 1e-4f);
  auto gamma = make({string_param("filename", "grey.png"), string_param("filter", "point"),
                     string_param("encoding", "gamma 2.2")});
  EXPECT_NEAR(gamma->evaluate(at(0.75f, 0.5f)).g, std::pow(0.8f, 2.2f), 1e-4f);
  // Float files are linear whatever the encoding says.
  auto exr = make({string_param("filename", "quad.exr"), string_param("encoding", "gamma 2")});
  expect_rgb_near(exr->evaluate(at(0.75f, 0.75f)), RGB(0, 1, 0));
}

TEST_F(ImageMap, ImagesAreSharedPerFileAndEncoding) {
  std::string path = (dir_ / "grey.png").string();
  auto a = cached_texture_image(path, {}, FileLoc{});
  EXPECT_EQ(a, cached_texture_image(path, {}, FileLoc{}));
  EXPECT_NE(a, cached_texture_image(path, *parse_image_encoding("linear"), FileLoc{}));
  EXPECT_FALSE(parse_image_encoding("gamma"));
  EXPECT_FALSE(parse_image_encoding("gamma -1"));
  EXPECT_FALSE(parse_image_encoding("srgb"));
}

TEST_F(ImageMap, Errors) {
  auto error_of = [&](std::vector<Parameter> params) -> std::string {
    try {
      make(std::move(params));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of({}), "s.pbrt:1:5: error: imagemap needs \"string filename\"");
  EXPECT_EQ(error_of({string_param("filename", "quad.exr"), string_param("wrap", "mirror", 3)}),
            "s.pbrt:3:5: error: unknown wrap mode 'mirror'; expected repeat, black or clamp");
  EXPECT_EQ(error_of({string_param("filename", "quad.exr"), string_param("encoding", "log", 2)}),
            "s.pbrt:2:5: error: unknown encoding 'log'; expected sRGB, linear or \"gamma "
            "<value>\"");
  std::string missing = error_of({string_param("filename", "nothere.png", 5)});
  EXPECT_EQ(missing.rfind("s.pbrt:5:5: error: cannot read image", 0), 0u) << missing;
}

}  // namespace
}  // namespace entropic
