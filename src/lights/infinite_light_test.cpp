#include <gtest/gtest.h>

#include <filesystem>

#include "lights/infinite_light.h"
#include "lights/test_support.h"

namespace entropic {
namespace {

std::shared_ptr<Light> make_light(std::vector<Parameter> params, const Transform& t = {},
                                  const std::string& dir = "") {
  ParamDict dict(std::move(params));
  return light_registry().create("infinite", dict, LightContext{t, dir}, {});
}

LightSampleContext at(const Point3& p, const Normal3& n = {}) { return {p, n, n}; }

Bounds3 unit_cube() {
  Bounds3 b;
  b.expand(Point3(-1, -1, -1));
  b.expand(Point3(1, 1, 1));
  return b;
}

// A dim image with a bright 3x2 patch at (x0, y0), and a colour gradient so that every
// channel differs.
Image spot_image(int w, int h, int x0, int y0) {
  Image image = Image::rgb(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.set_rgb(x, y, RGB(0.2f, 0.1f + 0.3f * x / w, 0.05f));
  for (int y = y0; y < y0 + 2; ++y)
    for (int x = x0; x < x0 + 3; ++x) image.set_rgb(x, y, RGB(60, 40, 20));
  return image;
}

TEST(UniformInfiniteLight, IrradianceOnASurfaceIsPiTimesL) {
  auto light = make_light({number_param(ParamType::RGB, "L", {0.5, 1, 2})});
  light->preprocess(unit_cube());
  LightSampleContext ctx = at({0.2f, 0.1f, 0}, normalize(Vec3(1, 2, 3)));
  PCG32 rng(5, 6);
  RGB sum(0);
  int n = 200000;
  for (int i = 0; i < n; ++i) {
    auto ls = light->sample_li(ctx, {rng.uniform(), rng.uniform()});
    ASSERT_TRUE(ls);
    EXPECT_EQ(ls->pdf, light->pdf_li(ctx, ls->wi, nullptr));
    sum += ls->L * (std::max(0.0f, dot(ls->wi, ctx.n)) / ls->pdf);
  }
  RGB e = sum / float(n);
  EXPECT_NEAR(e.r, kPi * 0.5f, 0.01f * kPi * 0.5f);
  EXPECT_NEAR(e.b, kPi * 2, 0.01f * kPi * 2);
  EXPECT_EQ(light->Le(Ray{{0, 0, 0}, {0, 1, 0}}), RGB(0.5f, 1, 2));
  EXPECT_NEAR(light->phi().g, 4 * kPi * kPi * 3, 1e-3);  // bounding radius sqrt(3)
}

TEST(UniformInfiniteLight, SampledDirectionsAreUniform) {
  auto light = make_light({});
  LightSampleContext ctx = at({0, 0, 0});
  auto sample = [&](Point2 u) -> std::optional<Vec3> {
    auto ls = light->sample_li(ctx, u);
    return ls ? std::optional<Vec3>(ls->wi) : std::nullopt;
  };
  auto pdf = [&](const Vec3& w) { return light->pdf_li(ctx, w, nullptr); };
  test::DirectionTest t = test::direction_chi_square(sample, pdf, 100000, Frame(), 16, 32, 1);
  EXPECT_GT(t.p_value, 0.01);
  EXPECT_NEAR(t.pdf_integral, 1, 1e-5);
}

TEST(UniformInfiniteLight, IlluminanceSetsTheRadiance) {
  auto light = make_light({number_param(ParamType::Float, "illuminance", {10})});
  EXPECT_NEAR(light->Le(Ray{{0, 0, 0}, {0, 0, 1}}).luminance(), 10 / kPi, 1e-5);
}

class ImageInfiniteLightTest : public testing::TestWithParam<EnvironmentMapping> {
 protected:
  Image image() const {
    return GetParam() == EnvironmentMapping::EqualArea ? spot_image(32, 32, 20, 9)
                                                       : spot_image(64, 32, 40, 11);
  }
  // An arbitrary rotation, so that light and world space differ.
  Transform rotation() const { return Transform::rotate(40, normalize(Vec3(1, 2, 0.5f))); }
};

TEST_P(ImageInfiniteLightTest, SampledDirectionsFollowPdfLi) {
  ImageInfiniteLight light(rotation(), image(), 1.5f);
  EXPECT_EQ(light.mapping(), GetParam());
  light.preprocess(unit_cube());
  LightSampleContext ctx = at({0.1f, 0.2f, 0.3f});
  int mismatched = 0;
  auto sample = [&](Point2 u) -> std::optional<Vec3> {
    auto ls = light.sample_li(ctx, u);
    if (!ls) return std::nullopt;
    // What sample_li reports must agree with Le and pdf_li along the same direction (up to
    // samples on pixel boundaries).
    RGB le = light.Le(Ray{ctx.p, ls->wi});
    float pdf = light.pdf_li(ctx, ls->wi, nullptr);
    if (!(le == ls->L) || std::abs(pdf - ls->pdf) > 1e-3f * pdf) ++mismatched;
    return ls->wi;
  };
  auto pdf = [&](const Vec3& w) { return light.pdf_li(ctx, w, nullptr); };
  int n = 200000;
  test::DirectionTest t = test::direction_chi_square(sample, pdf, n);
  EXPECT_GT(t.p_value, 0.01);
  EXPECT_NEAR(t.pdf_integral, 1, 5e-3);
  EXPECT_EQ(t.lost, 0);
  EXPECT_LT(mismatched, n / 1000);
}

TEST_P(ImageInfiniteLightTest, ImportanceSampledIrradianceMatchesQuadrature) {
  ImageInfiniteLight light(rotation(), image(), 1);
  Normal3 n = normalize(Vec3(0.3f, 0.4f, 1));
  LightSampleContext ctx = at({0, 0, 0}, n);
  // Reference: the cosine-weighted radiance on a fine (cos theta, phi) grid.
  double reference = 0;
  int nz = 512, nphi = 1024;
  for (int i = 0; i < nz; ++i) {
    for (int j = 0; j < nphi; ++j) {
      float z = -1 + 2 * (i + 0.5f) / nz, phi = 2 * kPi * (j + 0.5f) / nphi;
      Vec3 w = spherical_direction(safe_sqrt(1 - z * z), z, phi);
      reference += light.Le(Ray{ctx.p, w}).g * std::max(0.0f, dot(w, n));
    }
  }
  reference *= (2.0 / nz) * (2 * kPi / nphi);
  PCG32 rng(8, 9);
  double sum = 0, sum_sq = 0;
  int count = 200000;
  for (int i = 0; i < count; ++i) {
    auto ls = light.sample_li(ctx, {rng.uniform(), rng.uniform()});
    double f = ls ? ls->L.g * std::max(0.0f, dot(ls->wi, n)) / ls->pdf : 0;
    sum += f;
    sum_sq += f * f;
  }
  double mean = sum / count;
  double standard_error = std::sqrt((sum_sq / count - mean * mean) / count);
  EXPECT_LT(standard_error, 0.01 * reference);  // the sampling really follows the radiance
  EXPECT_NEAR(mean, reference, 4 * standard_error + 2e-3 * reference);
}

TEST_P(ImageInfiniteLightTest, ConstantImageMatchesTheUniformLight) {
  Image image = GetParam() == EnvironmentMapping::EqualArea ? Image::rgb(16, 16)
                                                            : Image::rgb(32, 16);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) image.set_rgb(x, y, RGB(0.5f, 1, 2));
  ImageInfiniteLight light(rotation(), image, 2);
  UniformInfiniteLight uniform(RGB(1, 2, 4));
  light.preprocess(unit_cube());
  uniform.preprocess(unit_cube());
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(light.phi()[c], uniform.phi()[c], 1e-4 * uniform.phi()[c]);
  EXPECT_NEAR(upper_hemisphere_illuminance(image, GetParam()), kPi * RGB(0.5f, 1, 2).luminance(),
              1e-4);
  // Exactly uniform for equal-area; within a row's sin(theta) variation for equirect.
  float pdf = light.pdf_li(at({}), normalize(Vec3(0.3f, 0.5f, 0.1f)), nullptr);
  EXPECT_NEAR(pdf, uniform_sphere_pdf(), 0.05f * uniform_sphere_pdf());
}

INSTANTIATE_TEST_SUITE_P(Mappings, ImageInfiniteLightTest,
                         testing::Values(EnvironmentMapping::EqualArea,
                                         EnvironmentMapping::Equirectangular),
                         [](const auto& info) {
                           return info.param == EnvironmentMapping::EqualArea ? "EqualArea"
                                                                              : "Equirect";
                         });

TEST(ImageInfiniteLight, LightSpaceOrientationOfBothMappings) {
  // +y in light space (equal-area: middle of the bottom edge; equirect: u = 1/4, v = 1/2)
  // turns to world +z under Rotate 90 about x.
  Transform t = Transform::rotate(90, {1, 0, 0});
  Ray up{{0, 0, 0}, {0, 0, 1}};
  ImageInfiniteLight equal_area(t, spot_image(32, 32, 15, 30), 1);
  EXPECT_EQ(equal_area.Le(up), RGB(60, 40, 20));
  ImageInfiniteLight equirect(t, spot_image(64, 32, 15, 15), 1);
  EXPECT_EQ(equirect.Le(up), RGB(60, 40, 20));
  EXPECT_EQ(equirect.Le(Ray{{0, 0, 0}, {0, 0, -1}}), RGB(0.2f, 0.1f + 0.3f * 48 / 64, 0.05f));
}

TEST(ImageInfiniteLight, UpperHemisphereIlluminanceIsExactForAnyResolution) {
  // Constant radiance c gives pi c, also when pixels straddle the equator or the axes.
  for (auto [w, h] : {std::pair(1, 1), std::pair(7, 7), std::pair(15, 15), std::pair(2, 1),
                      std::pair(14, 7)}) {
    Image image = Image::rgb(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) image.set_rgb(x, y, RGB(2));
    EnvironmentMapping m = *environment_mapping(w, h);
    EXPECT_NEAR(upper_hemisphere_illuminance(image, m), 2 * kPi, 1e-4) << w << "x" << h;
  }
}

TEST(ImageInfiniteLight, RejectsImagesThatAreNeitherSquareNorTwoToOne) {
  EXPECT_THROW(ImageInfiniteLight(Transform(), Image::rgb(30, 20), 1), std::invalid_argument);
}

TEST(InfiniteLightPlugin, ReadsTheImageFileAndScalesToIlluminance) {
  std::string dir = testing::TempDir() + "/entropic_infinite_light";
  std::filesystem::create_directories(dir);
  write_image(dir + "/env.exr", spot_image(16, 16, 3, 12));
  auto light = make_light({string_param("filename", "env.exr"),
                           number_param(ParamType::Float, "illuminance", {3})},
                          Transform(), dir);
  ASSERT_EQ(light->type(), LightType::Infinite);
  // The whole upper-hemisphere irradiance, by importance sampling, has luminance 3.
  LightSampleContext ctx = at({0, 0, 0}, {0, 0, 1});
  PCG32 rng(1, 1);
  double sum = 0;
  int count = 50000;
  for (int i = 0; i < count; ++i) {
    auto ls = light->sample_li(ctx, {rng.uniform(), rng.uniform()});
    if (ls) sum += ls->L.luminance() * std::max(0.0f, ls->wi.z) / ls->pdf;
  }
  EXPECT_NEAR(sum / count, 3, 0.03);

  write_image(dir + "/wide.exr", Image::rgb(30, 10));
  try {
    make_light({string_param("filename", "wide.exr", 8)}, Transform(), dir);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(),
                 "s.pbrt:8:5: error: environment map 'wide.exr' is 30x10; expected a square "
                 "equal-area octahedral image (pbrt-v4's format) or a 2:1 equirectangular one");
  }
}

TEST(InfiniteLightPlugin, RejectsBothLAndFilename) {
  try {
    make_light({number_param(ParamType::RGB, "L", {1, 1, 1}, 4),
                string_param("filename", "x.exr", 5)});
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(),
                 "s.pbrt:4:5: error: infinite light: give either 'L' or 'filename', not both");
  }
}

}  // namespace
}  // namespace entropic
