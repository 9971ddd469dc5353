// Bump and normal maps on real shapes: the shading normals pbrt-v4's construction gives for
// known displacements and normal-map texels, worked out by hand, and renders that show the
// bump in the shading and a flat normal map leaving it as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/test_params.h"
#include "materials/bump_map.h"
#include "materials/material.h"
#include "render_helpers.h"
#include "shapes/shape.h"

namespace entropic::test {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// d = a u + b v, a displacement whose derivatives are known exactly.
class LinearDisplacement final : public Texture {
 public:
  LinearDisplacement(float a, float b) : a_(a), b_(b) {}
  RGB evaluate(const TextureEvalContext& ctx) const override {
    return RGB(a_ * ctx.uv.x + b_ * ctx.uv.y);
  }

 private:
  float a_, b_;
};

void expect_near(const Vec3& got, const Vec3& want, float eps) {
  EXPECT_NEAR(got.x, want.x, eps);
  EXPECT_NEAR(got.y, want.y, eps);
  EXPECT_NEAR(got.z, want.z, eps);
}

std::shared_ptr<Geometry> shape(const std::string& name, std::vector<Parameter> params,
                                const ShapeContext& ctx = {}) {
  ParamDict dict(std::move(params), test_loc(1));
  return shape_registry().create(name, dict, ctx, test_loc(1)).at(0);
}

// The shading normal of a diffuse material bumped by `displacement`, at `si`.
Normal3 bumped_normal(std::shared_ptr<const Texture> displacement, const SurfaceInteraction& si) {
  NamedTextures textures;
  textures.float_textures["bump"] = std::move(displacement);
  MaterialContext ctx;
  ctx.textures = &textures;
  auto material = material_registry().create(
      "diffuse",
      ParamDict({string_param(ParamType::Texture, "displacement", {"bump"})}, test_loc(1)), ctx,
      test_loc(1));
  ScratchBuffer scratch;
  return material->bsdf(si, 0, scratch).shading_normal();
}

// A 2 x 1 quad in z = 0 with uv = (x / 2, y): dp/du = (2, 0, 0), dp/dv = (0, 1, 0).
const std::vector<double> kQuadP = {0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0};
const std::vector<double> kQuadUV = {0, 0, 1, 0, 1, 1, 0, 1};

TEST(BumpMap, TiltsAQuadByTheDisplacementGradient) {
  // d = a u + b v: dp'/du = (2, 0, a), dp'/dv = (0, 1, b), so ns is (-a, -2b, 2) normalised.
  const float a = 0.3f, b = -0.4f;
  const Vec3 expected = normalize(Vec3(-a, -2 * b, 2));
  Ray ray{{1, 0.5f, 1}, {0, 0, -1}};
  auto mesh = shape("trianglemesh",
                    {number_param(ParamType::Point3, "P", kQuadP),
                     number_param(ParamType::Integer, "indices", {0, 1, 2, 0, 2, 3}),
                     number_param(ParamType::Point2, "uv", kQuadUV)});
  SurfaceInteraction si = mesh->interaction(0, ray, PrimitiveHit{1, 0.25f, 0.25f});
  expect_near(si.dpdu, {2, 0, 0}, 1e-6f);
  expect_near(si.dpdv, {0, 1, 0}, 1e-6f);
  expect_near(bumped_normal(std::make_shared<LinearDisplacement>(a, b), si), expected, 2e-4f);

  // The same quad with per-vertex normals (all +z) takes pbrt-v4's shading-normal path, whose
  // dpdv is ns x dpdu = (0, 2, 0), the length of dpdu: dp'/dv = (0, 2, b) and ns along
  // (-a, -b, 2). As a bilinear patch (corners p00, p10, p01, p11) the patch's own derivatives
  // give the quad's answer.
  auto shaded = shape("trianglemesh",
                      {number_param(ParamType::Point3, "P", kQuadP),
                       number_param(ParamType::Integer, "indices", {0, 1, 2, 0, 2, 3}),
                       number_param(ParamType::Point2, "uv", kQuadUV),
                       number_param(ParamType::Normal3, "N", {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1})});
  SurfaceInteraction sj = shaded->interaction(1, ray, PrimitiveHit{1, 0.25f, 0.25f});
  expect_near(sj.dpdv, {0, 2, 0}, 1e-6f);
  expect_near(bumped_normal(std::make_shared<LinearDisplacement>(a, b), sj),
              normalize(Vec3(-a, -b, 2)), 2e-4f);
  auto patch = shape("bilinearmesh",
                     {number_param(ParamType::Point3, "P", {0, 0, 0, 2, 0, 0, 0, 1, 0, 2, 1, 0}),
                      number_param(ParamType::Point2, "uv", {0, 0, 1, 0, 0, 1, 1, 1})});
  SurfaceInteraction sk = patch->interaction(0, ray, PrimitiveHit{1, 0.5f, 0.5f});
  expect_near(sk.dpdu, {2, 0, 0}, 1e-6f);
  expect_near(sk.dpdv, {0, 1, 0}, 1e-6f);
  expect_near(bumped_normal(std::make_shared<LinearDisplacement>(a, b), sk), expected, 2e-4f);
}

TEST(BumpMap, TiltsASphereByTheDisplacementGradientAndItsCurvature) {
  // The unit sphere at (1, 0, 0): phi = 0, theta = pi / 2, v = 1 - theta / pi = 1/2, with
  // dp/du = (0, 2 pi, 0), dp/dv = (0, 0, pi), dn/du = dp/du, dn/dv = dp/dv. For d = a v:
  // dp'/du = (0, 2 pi (1 + a/2), 0) and dp'/dv = (a, 0, pi (1 + a/2)), whose cross product
  // is along (pi (1 + a/2), 0, -a): a radius growing northwards tilts the normal south.
  const float a = 0.5f;
  auto sphere = shape("sphere", {});
  Ray ray{{3, 0, 0}, {-1, 0, 0}};
  auto hit = sphere->intersect(0, ray, 0);
  ASSERT_TRUE(hit);
  SurfaceInteraction si = sphere->interaction(0, ray, *hit);
  expect_near(si.dpdu, {0, 2 * kPi, 0}, 1e-5f);
  expect_near(si.dpdv, {0, 0, kPi}, 1e-5f);
  expect_near(si.dndu, {0, 2 * kPi, 0}, 1e-5f);
  expect_near(si.dndv, {0, 0, kPi}, 1e-5f);
  expect_near(bumped_normal(std::make_shared<LinearDisplacement>(0, a), si),
              normalize(Vec3(kPi * (1 + a / 2), 0, -a)), 2e-4f);
  // A constant displacement only grows the sphere: the normal stays radial.
  expect_near(bumped_normal(std::make_shared<ConstantTexture>(RGB(0.25f)), si), {1, 0, 0}, 1e-5f);

  // Scaled by 2 (radius 2): dn/du keeps its length (the unit normal turns as fast), so the
  // same displacement tilts less: (2 pi (1 + a/4), 0, -a) by the same construction with r = 2.
  auto big = shape("sphere", {}, ShapeContext{Transform::scale(2, 2, 2), false, "", {}});
  auto big_hit = big->intersect(0, ray, 0);
  ASSERT_TRUE(big_hit);
  SurfaceInteraction sb = big->interaction(0, ray, *big_hit);
  expect_near(sb.dndu, {0, 2 * kPi, 0}, 1e-5f);
  expect_near(bumped_normal(std::make_shared<LinearDisplacement>(0, a), sb),
              normalize(Vec3(2 * kPi * (1 + a / 4), 0, -a)), 2e-4f);
}

// A normal map's texel (r, g, b) is the tangent-space normal 2 (r, g, b) - 1 in the frame
// (dpdu, ns x dpdu, ns), read at (u, 1 - v): row 0 of the file is the top (v near 1).
TEST(NormalMap, MapsATexelIntoTheShadingFrame) {
  std::string dir = ::testing::TempDir() + "entropic_normal_map";
  std::filesystem::create_directories(dir);
  Image map = Image::rgb(2, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) map.set_rgb(x, y, RGB(0.5f, 0.5f, 1));
  map.set_rgb(0, 0, RGB(0.8f, 0.5f, 0.9f));  // top left: (0.6, 0, 0.8)
  write_image(dir + "/normals.exr", map);
  MaterialContext ctx;
  ctx.search_directory = dir;
  auto material = material_registry().create(
      "diffuse", ParamDict({string_param("normalmap", "normals.exr")}, test_loc(1)), ctx,
      test_loc(1));
  auto mesh = shape("trianglemesh",
                    {number_param(ParamType::Point3, "P", kQuadP),
                     number_param(ParamType::Integer, "indices", {0, 1, 2, 0, 2, 3}),
                     number_param(ParamType::Point2, "uv", kQuadUV)});
  ScratchBuffer scratch;
  Ray ray{{0.5f, 0.75f, 1}, {0, 0, -1}};
  // uv (0.25, 0.75) is the centre of the top-left texel: triangle 1 (p0, p2, p3) at
  // barycentrics b1 = 0.25 (p2), b2 = 0.5 (p3).
  SurfaceInteraction si = mesh->interaction(1, ray, PrimitiveHit{1, 0.25f, 0.5f});
  ASSERT_NEAR(si.uv.x, 0.25f, 1e-6f);
  ASSERT_NEAR(si.uv.y, 0.75f, 1e-6f);
  expect_near(material->bsdf(si, 0, scratch).shading_normal(), {0.6f, 0, 0.8f}, 1e-5f);
  // The top-right texel is flat: triangle 0 (p0, p1, p2) at b2 = 0.75 is uv (0.75, 0.75).
  si = mesh->interaction(0, ray, PrimitiveHit{1, 0, 0.75f});
  expect_near(material->bsdf(si, 0, scratch).shading_normal(), {0, 0, 1}, 1e-6f);
  // Rotated 90 degrees about z the quad's dpdu is +y, and the tilt follows it.
  auto turned = shape("trianglemesh",
                      {number_param(ParamType::Point3, "P", kQuadP),
                       number_param(ParamType::Integer, "indices", {0, 1, 2, 0, 2, 3}),
                       number_param(ParamType::Point2, "uv", kQuadUV)},
                      ShapeContext{Transform::rotate(90, {0, 0, 1}), false, "", {}});
  SurfaceInteraction st = turned->interaction(1, ray, PrimitiveHit{1, 0.25f, 0.5f});
  expect_near(material->bsdf(st, 0, scratch).shading_normal(), {0, 0.6f, 0.8f}, 1e-5f);
}

// An orthographic view straight down on a diffuse quad (albedo 0.5) lit from straight above
// by a distant light of irradiance pi: each pixel is 0.5 cos(ns, z), so 0.5 unbumped.
std::string lit_quad(const std::string& material_params) {
  return R"(
LookAt 0 0 5  0 0 0  0 1 0
Camera "orthographic" "float screenwindow" [ -0.8 0.8 -0.8 0.8 ]
Film "rgb" "integer xresolution" [ 8 ] "integer yresolution" [ 8 ]
Sampler "independent" "integer pixelsamples" [ 4 ]
Integrator "path" "integer maxdepth" [ 1 ]
WorldBegin
LightSource "distant" "point3 from" [ 0 0 1 ] "point3 to" [ 0 0 0 ] "rgb L" [ 3.14159265 3.14159265 3.14159265 ]
Texture "ramp" "float" "imagemap" "string filename" "ramp.exr" "string encoding" "linear"
Material "diffuse" )" + material_params + R"(
Shape "trianglemesh" "point3 P" [ -1 -1 0  1 -1 0  1 1 0  -1 1 0 ]
  "integer indices" [ 0 1 2 0 2 3 ] "point2 uv" [ 0.25 0.25  0.75 0.25  0.75 0.75  0.25 0.75 ]
)";
}

TEST(BumpMap, ChangesTheShadingOfARenderAndAFlatNormalMapDoesNot) {
  std::string dir = ::testing::TempDir() + "entropic_bump_render";
  std::filesystem::create_directories(dir);
  // Texel centres at s = 0.25 and 0.75 hold 0 and 1: d = 2 s - 0.5 over the quad, whose u
  // runs from 0.25 to 0.75 over x in [-1, 1], so dp/du = (4, 0, 0) and dd/du = 2:
  // dp'/du = (4, 0, 2), dp'/dv = (0, 4, 0), ns = (-1, 0, 2) / sqrt(5), cos = 2 / sqrt(5).
  Image ramp = Image::rgb(2, 1);
  ramp.set_rgb(1, 0, RGB(1));
  write_image(dir + "/ramp.exr", ramp);
  Image flat_map = Image::rgb(1, 1);
  flat_map.set_rgb(0, 0, RGB(0.5f, 0.5f, 1));
  write_image(dir + "/flat.exr", flat_map);
  std::string name = dir + "/scene.pbrt";

  Image plain = render_scene_text(lit_quad(""), name);
  Image bumped = render_scene_text(lit_quad("\"texture displacement\" \"ramp\""), name);
  Image flat = render_scene_text(lit_quad("\"string normalmap\" \"flat.exr\""), name);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(plain.at(x, y, c), 0.5f, 1e-5f) << x << "," << y;
        ASSERT_NEAR(bumped.at(x, y, c), 0.5f * 2 / std::sqrt(5.0f), 2e-4f) << x << "," << y;
        ASSERT_NEAR(flat.at(x, y, c), plain.at(x, y, c), 1e-6f) << x << "," << y;
      }
}

}  // namespace
}  // namespace entropic::test
