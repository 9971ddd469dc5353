// The adaptive image loops on a scene without geometry: an integrator whose radiance is a
// vertical edge (bright right of x = 0.05 in the orthographic camera's screen window [-1, 1]),
// so that column 8 of a 16-pixel-wide image straddles it and every other pixel is flat.
#include <Imath/half.h>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>

#include "core/test_params.h"
#include "integrators/ray_integrator.h"
#include "scene/scene.h"

namespace entropic {
namespace {

constexpr int kRes = 16;
constexpr int kEdgeColumn = 8;

class EdgeIntegrator final : public RayIntegrator {
 public:
  explicit EdgeIntegrator(RGB bright = RGB(1, 0.8f, 0.6f)) : bright_(bright) {}
  RGB Li(const Scene&, const Ray& ray, Sampler&, ScratchBuffer&, RayCounters& counters,
         FirstHit* first_hit) const override {
    ++counters.rays;
    if (first_hit) *first_hit = FirstHit{2, 1};
    return ray.o.x > 0.05f ? bright_ : RGB(0.1f);
  }

 protected:
  void prepare(const Scene&) override {}

 private:
  RGB bright_;
};

FileLoc loc() { return test_file_loc("s.pbrt", 3, 1); }

Parameter int_param(const std::string& n, int v) {
  return make_number_param(ParamType::Integer, n, {double(v)}, loc());
}
Parameter float_param(const std::string& n, float v) {
  return make_number_param(ParamType::Float, n, {double(v)}, loc());
}
Parameter string_param(const std::string& n, const std::string& v) {
  return make_string_param(ParamType::String, n, {v}, loc());
}

Scene make_scene(const std::string& sampler, std::vector<Parameter> sampler_params,
                 int res = kRes, const std::string& filter = "box",
                 std::vector<Parameter> filter_params = {}) {
  Scene scene;
  scene.filter = filter_registry().create(filter, ParamDict(std::move(filter_params), loc()),
                                          FilterContext{}, loc());
  scene.film = film_registry().create(
      "rgb",
      ParamDict({int_param("xresolution", res), int_param("yresolution", res),
                 bool_param("writemaps", true)},
                loc()),
      FilmContext{scene.filter}, loc());
  scene.camera = camera_registry().create("orthographic", ParamDict({}, loc()),
                                          CameraContext{Transform(), {res, res}, 35, ""}, loc());
  scene.sampler = sampler_registry().create(sampler, ParamDict(std::move(sampler_params), loc()),
                                            SamplerContext{{res, res}}, loc());
  return scene;
}

RenderStats render_with(RayIntegrator& integrator, Scene& scene, int threads) {
  tbb::task_arena arena(threads);
  RenderStats stats;
  arena.execute([&] { stats = integrator.render(scene, RenderOptions{true}); });
  return stats;
}

RenderStats render(Scene& scene, int threads = 1, RGB bright = RGB(1, 0.8f, 0.6f)) {
  EdgeIntegrator integrator(bright);
  return render_with(integrator, scene, threads);
}

// The spp channel must equal the film's own sample counts; returns their sum.
long long check_spp_map(const Film& film) {
  EXPECT_EQ(film.extra_channels(), (std::vector<std::string>{"spp", "contrast", "Qc", "Qg"}));
  long long total = 0;
  const Bounds2i b = film.pixel_bounds();
  for (int y = b.min.y; y < b.max.y; ++y)
    for (int x = b.min.x; x < b.max.x; ++x) {
      EXPECT_EQ(film.channel({x, y}, 0), float(film.pixel_samples({x, y})));
      total += film.pixel_samples({x, y});
    }
  return total;
}

TEST(AdaptiveRender, InfiniteThresholdEqualsUniformSamplingBitwise) {
  Scene uniform = make_scene("sobol", {int_param("pixelsamples", 8)});
  Scene adaptive = make_scene("adaptive", {int_param("initialsamples", 8),
                                           float_param("threshold", kInfinity)});
  render(uniform);
  RenderStats stats = render(adaptive);
  EXPECT_EQ(stats.min_spp, 8u);
  EXPECT_EQ(stats.max_spp, 8u);
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      RGB a = uniform.film->pixel_rgb({x, y}), b = adaptive.film->pixel_rgb({x, y});
      EXPECT_EQ(a.r, b.r);
      EXPECT_EQ(a.g, b.g);
      EXPECT_EQ(a.b, b.b);
    }
}

// Under a threshold the thesis preset refines each pixel on its own thread: the image is the
// same for one and two threads.
TEST(AdaptiveRender, BatchRefinesTheEdgeOnly) {
  std::vector<Parameter> params{float_param("threshold", 1e-4f), int_param("maxspp", 64),
                                string_param("preset", "thesis")};
  Scene scene = make_scene("adaptive", params), two = make_scene("adaptive", params);
  RenderStats stats = render(scene, 1);
  render(two, 2);
  const Film& film = *scene.film;
  long long total = check_spp_map(film);
  EXPECT_EQ(uint64_t(total), stats.camera_samples);
  EXPECT_EQ(stats.min_spp, 8u);
  EXPECT_GT(stats.max_spp, 8u);
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      long long n = film.pixel_samples({x, y});
      if (x == kEdgeColumn) EXPECT_GT(n, 8) << x << " " << y;
      else EXPECT_EQ(n, 8) << x << " " << y;
      EXPECT_EQ((n - 8) % 8, 0);  // whole batches below maxspp 64
      EXPECT_LE(n, 64);
      EXPECT_EQ(two.film->pixel_samples({x, y}), n);
      EXPECT_EQ(two.film->pixel_rgb({x, y}), film.pixel_rgb({x, y}));
    }
  EXPECT_GT(film.channel({kEdgeColumn, 3}, 1), 0);  // contrast the criterion saw
  EXPECT_EQ(film.channel({2, 3}, 1), 0);
  EXPECT_FLOAT_EQ(film.channel({2, 3}, 2), 1);  // flat pixel: colour quality 1
}

TEST(AdaptiveRender, BatchTargetSppIsReachedAndDeterministic) {
  std::vector<Parameter> params{float_param("targetspp", 12), int_param("maxspp", 256),
                                string_param("preset", "thesis")};
  Scene one = make_scene("adaptive", params), two = make_scene("adaptive", params);
  RenderStats s1 = render(one, 1), s2 = render(two, 2);
  EXPECT_NEAR(s1.avg_spp, 12, 12 * 0.02);
  EXPECT_EQ(check_spp_map(*one.film), llround(12.0 * kRes * kRes));
  // The budget goes to the edge first.
  EXPECT_GT(one.film->pixel_samples({kEdgeColumn, 0}), one.film->pixel_samples({0, 0}));
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      EXPECT_EQ(one.film->pixel_rgb({x, y}).r, two.film->pixel_rgb({x, y}).r);
      EXPECT_EQ(one.film->pixel_samples({x, y}), two.film->pixel_samples({x, y}));
    }
  EXPECT_EQ(s1.camera_samples, s2.camera_samples);
}

// The display preset pools each pixel's neighbourhood: the edge column and the columns on
// either side of it are refined (16 first samples, batches of 8), every other pixel is flat
// and so is its neighbourhood.
TEST(AdaptiveRender, DisplayPresetRefinesTheEdgeAndItsNeighbours) {
  Scene scene = make_scene("adaptive", {float_param("threshold", 1e-6f), int_param("maxspp", 64)});
  RenderStats stats = render(scene);
  EXPECT_EQ(uint64_t(check_spp_map(*scene.film)), stats.camera_samples);
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      long long n = scene.film->pixel_samples({x, y});
      if (std::abs(x - kEdgeColumn) <= 1) EXPECT_EQ(n, 64) << x << " " << y;
      else EXPECT_EQ(n, 16) << x << " " << y;
    }
  // The contrast map holds the priority the pixel ended with; flat neighbourhoods have none.
  EXPECT_GT(scene.film->channel({kEdgeColumn - 1, 3}, 1), 0);
  EXPECT_EQ(scene.film->channel({2, 3}, 1), 0);
}

// The cycles preset dilates the unconverged edge pixels to their neighbours: the same three
// columns are refined.
TEST(AdaptiveRender, CyclesPresetDilatesToTheNeighbours) {
  Scene scene = make_scene("adaptive", {string_param("preset", "cycles"),
                                        float_param("threshold", 1e-6f), int_param("maxspp", 64)});
  render(scene);
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x)
      EXPECT_EQ(scene.film->pixel_samples({x, y}), std::abs(x - kEdgeColumn) <= 1 ? 64 : 16)
          << x << " " << y;
}

// At 32x32 the edge is column 16, the first of the right tiles, so the dilation crosses the
// border of the 16x16 tiles: column 15 reads column 16's value from another tile.
constexpr int kTiledRes = 32;
constexpr int kTiledEdgeColumn = 16;

TEST(AdaptiveRender, CyclesPresetDilatesAcrossTileBorders) {
  Scene scene = make_scene("adaptive", {string_param("preset", "cycles"),
                                        float_param("threshold", 1e-6f), int_param("maxspp", 64)},
                           kTiledRes);
  render(scene, 2);
  for (int y = 0; y < kTiledRes; ++y)
    for (int x = 0; x < kTiledRes; ++x)
      EXPECT_EQ(scene.film->pixel_samples({x, y}),
                std::abs(x - kTiledEdgeColumn) <= 1 ? 64 : 16)
          << x << " " << y;
}

// The budgeted thesis and cycles presets share the budget among tiles in phases: the total is
// exact, the (dilated) edge gets more than any flat pixel, and one and two threads give the
// same image.
TEST(AdaptiveRender, BudgetedTilesAreExactAndDeterministic) {
  for (const char* preset : {"thesis", "cycles"}) {
    SCOPED_TRACE(preset);
    std::vector<Parameter> params{float_param("targetspp", 12), int_param("maxspp", 256),
                                  string_param("preset", preset)};
    Scene one = make_scene("adaptive", params, kTiledRes),
          two = make_scene("adaptive", params, kTiledRes);
    RenderStats s1 = render(one, 1), s2 = render(two, 2);
    EXPECT_EQ(s1.camera_samples, 12u * kTiledRes * kTiledRes);
    EXPECT_EQ(check_spp_map(*one.film), 12LL * kTiledRes * kTiledRes);
    const int reach = std::string(preset) == "cycles" ? 1 : 0;
    int least_refined = 1 << 30, most_flat = 0;
    for (int y = 0; y < kTiledRes; ++y)
      for (int x = 0; x < kTiledRes; ++x) {
        const int n = one.film->pixel_samples({x, y});
        if (std::abs(x - kTiledEdgeColumn) <= reach) least_refined = std::min(least_refined, n);
        else most_flat = std::max(most_flat, n);
        EXPECT_EQ(n, two.film->pixel_samples({x, y}));
        EXPECT_EQ(one.film->pixel_rgb({x, y}), two.film->pixel_rgb({x, y}));
      }
    EXPECT_GT(least_refined, most_flat);
  }
}

// A pixel that shows as white whatever its noise counts only its linear error (at a tenth of
// the weight of a display error near white): with the bright side at 4 (the edge pixels'
// robust mean luminance about 0.6 * 4, above white) the edge stops earlier at the same
// threshold than with a bright side below white, although its radiance spreads five times as
// much.
TEST(AdaptiveRender, DisplayPresetCountsOnlyTheLinearErrorOfWhitePixels) {
  Scene white = make_scene("adaptive", {float_param("threshold", 2e-3f)});
  Scene grey = make_scene("adaptive", {float_param("threshold", 2e-3f)});
  render(white, 1, RGB(4));
  render(grey, 1);
  long long white_edge = 0, grey_edge = 0;
  for (int y = 0; y < kRes; ++y) {
    white_edge += white.film->pixel_samples({kEdgeColumn, y});
    grey_edge += grey.film->pixel_samples({kEdgeColumn, y});
  }
  EXPECT_GT(white_edge, 16 * kRes);  // refined all the same
  EXPECT_LT(white_edge, grey_edge);
}

TEST(AdaptiveRender, DisplayPresetTargetIsExactAndDeterministic) {
  std::vector<Parameter> params{float_param("targetspp", 24)};
  Scene one = make_scene("adaptive", params), two = make_scene("adaptive", params);
  RenderStats s1 = render(one, 1), s2 = render(two, 2);
  EXPECT_EQ(s1.camera_samples, 24u * kRes * kRes);
  // 8 first samples (the power of two nearest 24 / 4, raised to 8), batches of 4: the budget
  // goes to the edge and its neighbours first.
  EXPECT_EQ(s1.min_spp, 8u);
  EXPECT_GT(one.film->pixel_samples({kEdgeColumn, 0}), one.film->pixel_samples({0, 0}));
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      EXPECT_EQ(one.film->pixel_samples({x, y}), two.film->pixel_samples({x, y}));
      EXPECT_EQ(one.film->pixel_rgb({x, y}).r, two.film->pixel_rgb({x, y}).r);
    }
  EXPECT_EQ(s2.camera_samples, s1.camera_samples);
}

// Without writemaps the film gets no extra channels (and the loop keeps no statistics for
// them).
TEST(AdaptiveRender, MapsOnlyWhenAsked) {
  Scene scene = make_scene("adaptive", {float_param("targetspp", 24)});
  FilmSettings settings = scene.film->settings();
  settings.write_maps = false;
  scene.film = std::make_shared<Film>(settings, scene.filter);
  RenderStats stats = render(scene);
  EXPECT_TRUE(scene.film->extra_channels().empty());
  EXPECT_EQ(stats.camera_samples, 24u * kRes * kRes);
}

TEST(AdaptiveRender, SupersampleSharesTheBudgetByContrast) {
  Scene scene = make_scene("adaptive", {string_param("scheme", "supersample"),
                                        float_param("targetspp", 16), int_param("maxspp", 128)});
  RenderStats stats = render(scene);
  EXPECT_EQ(check_spp_map(*scene.film), 16LL * kRes * kRes);
  EXPECT_DOUBLE_EQ(stats.avg_spp, 16);
  // Only the 16 edge pixels have contrast: of the 8 * 256 extra samples they take 120 each (up
  // to maxspp 128); the other 128 go uniformly to the 240 flat pixels, 0 or 1 each.
  int flat_extra = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      long long n = scene.film->pixel_samples({x, y});
      if (x == kEdgeColumn) EXPECT_EQ(n, 128);
      else EXPECT_TRUE(n == 8 || n == 9) << n;
      if (x != kEdgeColumn) flat_extra += int(n - 8);
    }
  EXPECT_EQ(flat_extra, 128);
}

TEST(AdaptiveRender, TreeSamplesAreNodeSamplesTimesLeaves) {
  std::vector<Parameter> params{string_param("scheme", "tree"), float_param("threshold", 1e-4f)};
  Scene scene = make_scene("adaptive", params), two = make_scene("adaptive", params);
  RenderStats stats = render(scene, 1);
  render(two, 2);
  long long total = check_spp_map(*scene.film);
  EXPECT_EQ(uint64_t(total), stats.camera_samples);
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      long long n = scene.film->pixel_samples({x, y});
      EXPECT_EQ(n % 8, 0);
      EXPECT_EQ((n / 8 - 1) % 3, 0);  // every split turns one leaf into four
      if (x == kEdgeColumn) EXPECT_GT(n, 8);
      else EXPECT_EQ(n, 8);
      EXPECT_EQ(scene.film->pixel_rgb({x, y}).g, two.film->pixel_rgb({x, y}).g);
    }
  // A flat pixel's tree estimate is its colour as the tree keeps it (integrators/tree_sample.h:
  // a half, 0.1 to 11 significant bits).
  EXPECT_FLOAT_EQ(scene.film->pixel_rgb({0, 0}).r, float(Imath::half(0.1f)));
  // The edge pixel's estimate lies between the two sides.
  RGB edge = scene.film->pixel_rgb({kEdgeColumn, 5});
  EXPECT_GT(edge.r, 0.1f);
  EXPECT_LT(edge.r, 1.0f);
}

// The tree reconstructs through the film's filter. The edge (screen x = 0.05) is at pixel
// x = 8.4, 0.1 left of the edge column's centre; through a triangle filter of radius 2 the
// bright side has 0.5 + 0.1 (2 - 0.05) / 4 = 0.549 of the column's filter mass, so its red is
// 0.1 + 0.549 * 0.9 = 0.594, where box reconstruction inside the pixel gives 0.1 + 0.6 * 0.9
// = 0.64. The tree's column is within 0.025 of the filter's value (0.575: the tree stops
// some leaves whose 8 samples missed the other side, a bias of its own) and so far from the
// box's; each pixel is within 0.05 of a uniform render's.
TEST(AdaptiveRender, TreeReconstructsThroughTheFilmFilterAtAnEdge) {
  auto filter_params = [] { return std::vector<Parameter>{float_param("xradius", 2),
                                                          float_param("yradius", 2)}; };
  Scene uniform = make_scene("sobol", {int_param("pixelsamples", 512)}, kRes, "triangle",
                             filter_params());
  Scene tree = make_scene(
      "adaptive", {string_param("scheme", "tree"), float_param("threshold", 1e-4f)}, kRes,
      "triangle", filter_params());
  render(uniform);
  render(tree);
  double sum = 0;
  for (int y = 0; y < kRes; ++y) {
    const float r = tree.film->pixel_rgb({kEdgeColumn, y}).r;
    EXPECT_NEAR(r, uniform.film->pixel_rgb({kEdgeColumn, y}).r, 0.05) << y;
    sum += r;
  }
  EXPECT_NEAR(sum / kRes, 0.594, 0.025);
}

// The tree keeps the signs of the filter's weights: through Mitchell's filter (B = C = 1/3,
// radius 2) the column left of the edge rings below the dark side's 0.1, which no positively
// weighted mean of the two sides can. Its centre is 0.9 left of the edge, so its red is 0.1 +
// 0.9 (integral of m over [0.9, 2]) / (integral of m) = 0.0952, m the Mitchell cubic, where
// |m| would give 0.1249. (Right of the edge the dark side holds 1.7% of the footprint's |m|,
// which most rows' first 8 samples miss: the tree's own bias, not the filter's.)
TEST(AdaptiveRender, TreeKeepsTheSignsOfTheFilterWeights) {
  Scene tree = make_scene(
      "adaptive", {string_param("scheme", "tree"), float_param("threshold", 1e-4f)}, kRes,
      "mitchell");
  render(tree);
  double left = 0;
  for (int y = 0; y < kRes; ++y) left += tree.film->pixel_rgb({kEdgeColumn - 1, y}).r / kRes;
  EXPECT_LT(left, 0.1);
  EXPECT_NEAR(left, 0.0952, 0.005);
}

TEST(AdaptiveRender, SupersampleCapsAtMaxSppAndKeepsTheExactTotal) {
  // 12.5 spp: 3200 samples, 1152 beyond the first 8 of every pixel. The 16 edge pixels would
  // take 72 each, so they are capped at maxspp 64 (56 extra each, 896); the other 256 go to the
  // 240 flat pixels (contrast 0, so uniformly): 1 each, and the 16 left over by largest
  // remainder (all equal) to the first 16 flat pixels in image order.
  Scene scene = make_scene("adaptive", {string_param("scheme", "supersample"),
                                        float_param("targetspp", 12.5f), int_param("maxspp", 64)});
  RenderStats stats = render(scene);
  EXPECT_EQ(check_spp_map(*scene.film), 3200);
  EXPECT_EQ(stats.camera_samples, 3200u);
  int flat_seen = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      long long n = scene.film->pixel_samples({x, y});
      if (x == kEdgeColumn) {
        EXPECT_EQ(n, 64);
      } else {
        EXPECT_EQ(n, flat_seen < 16 ? 10 : 9) << x << " " << y;
        ++flat_seen;
      }
    }
}

TEST(AdaptiveRender, TreeTargetSppSplitsTheHighestLeavesFirstAndIsDeterministic) {
  std::vector<Parameter> params{string_param("scheme", "tree"), float_param("targetspp", 16)};
  Scene one = make_scene("adaptive", params), two = make_scene("adaptive", params);
  RenderStats s1 = render(one, 1), s2 = render(two, 2);
  // 8 samples per root, then splits of 3 * 8 new samples: llround(2048 / 24) = 85 splits.
  EXPECT_EQ(s1.camera_samples, 2048u + 85 * 24);
  EXPECT_EQ(check_spp_map(*one.film), 2048 + 85 * 24);
  EXPECT_NEAR(s1.avg_spp, 16, 16 * 0.02);
  // Only leaves that straddle the edge have contrast: 7 splits per edge pixel (the pixel, two
  // level-2 and four level-3 leaves) would take 112 splits, so the 85 all go to the edge.
  long long edge_total = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      long long n = one.film->pixel_samples({x, y});
      EXPECT_EQ(n % 8, 0);
      EXPECT_EQ((n / 8 - 1) % 3, 0);
      if (x == kEdgeColumn) edge_total += n;
      else EXPECT_EQ(n, 8) << x << " " << y;
      EXPECT_EQ(n, two.film->pixel_samples({x, y}));
      RGB a = one.film->pixel_rgb({x, y}), b = two.film->pixel_rgb({x, y});
      EXPECT_EQ(a.r, b.r);
      EXPECT_EQ(a.g, b.g);
      EXPECT_EQ(a.b, b.b);
    }
  EXPECT_EQ(edge_total, 16 * 8 + 85 * 24);
  EXPECT_EQ(s1.camera_samples, s2.camera_samples);

  // A budget beyond what the edge asks for reaches the flat pixels too, still within 2%:
  // llround(8192 / 24) = 341 splits.
  Scene more = make_scene("adaptive", {string_param("scheme", "tree"),
                                       float_param("targetspp", 40)});
  RenderStats s3 = render(more, 2);
  EXPECT_EQ(s3.camera_samples, 2048u + 341 * 24);
  EXPECT_NEAR(s3.avg_spp, 40, 40 * 0.02);
  EXPECT_GT(more.film->pixel_samples({0, 0}), 8);
}

// Rare bright paths, the case where stopping on a pixel's own samples biases it (Kirk and
// Arvo): grey 0.05, except with probability p = 0.02 + 0.05 (x + 1) (x the camera ray's screen
// position in [-1, 1]) grey 0.8, decided by the sample's next dimension. The image's mean
// luminance is 0.05 + 0.75 * 0.07 = 0.1025 (p's mean over the screen is its centre value).
class RareLightIntegrator final : public RayIntegrator {
 public:
  RGB Li(const Scene&, const Ray& ray, Sampler& sampler, ScratchBuffer&, RayCounters& counters,
         FirstHit*) const override {
    ++counters.rays;
    const float p = 0.02f + 0.05f * (ray.o.x + 1);
    return sampler.get_1d() < p ? RGB(0.8f) : RGB(0.05f);
  }

 protected:
  void prepare(const Scene&) override {}
};

// The signed relative bias of the image's mean luminance against the analytic 0.1025.
double mean_luminance_bias(const std::string& sampler, std::vector<Parameter> params) {
  constexpr int kBiasRes = 128;
  Scene scene = make_scene(sampler, std::move(params), kBiasRes);
  RareLightIntegrator integrator;
  render_with(integrator, scene, 2);
  double sum = 0;
  for (int y = 0; y < kBiasRes; ++y)
    for (int x = 0; x < kBiasRes; ++x) sum += scene.film->pixel_rgb({x, y}).luminance();
  return sum / (kBiasRes * kBiasRes) / 0.1025 - 1;
}

// The default set-up keeps the mean luminance within 0.5% at 60 spp on average. The uniform
// render shows how close the sample values come to the analytic mean (sobol), and the thesis
// preset that the test sees a stopping bias where there is one.
TEST(AdaptiveRender, DefaultSetUpBiasIsBelowHalfAPercent) {
  const double uniform = mean_luminance_bias("sobol", {int_param("pixelsamples", 64)});
  const double display = mean_luminance_bias("adaptive", {float_param("targetspp", 60)});
  const double thesis = mean_luminance_bias(
      "adaptive", {float_param("targetspp", 60), string_param("preset", "thesis")});
  EXPECT_LT(std::abs(uniform), 0.001) << uniform;
  EXPECT_LT(std::abs(display), 0.005) << display;
  EXPECT_LT(thesis, -0.01) << thesis;
}

// The display preset refines tiles of 16 x 16 pixels on their own threads: a 40 x 40 image has
// nine of them (the last row and column narrower), and its samples and image are the same
// for one and two threads.
TEST(AdaptiveRender, DisplayPresetTilesAreBitwiseTheSameForAnyThreadCount) {
  constexpr int kTiledRes = 40;
  RareLightIntegrator integrator;
  std::vector<Scene> scenes;
  for (int threads = 1; threads <= 2; ++threads) {
    scenes.push_back(make_scene("adaptive", {float_param("targetspp", 24)}, kTiledRes));
    render_with(integrator, scenes.back(), threads);
  }
  long long total = 0;
  for (int y = 0; y < kTiledRes; ++y)
    for (int x = 0; x < kTiledRes; ++x) {
      total += scenes[0].film->pixel_samples({x, y});
      for (size_t k = 1; k < scenes.size(); ++k) {
        EXPECT_EQ(scenes[k].film->pixel_samples({x, y}), scenes[0].film->pixel_samples({x, y}));
        EXPECT_EQ(scenes[k].film->pixel_rgb({x, y}).r, scenes[0].film->pixel_rgb({x, y}).r);
      }
    }
  EXPECT_EQ(total, 24LL * kTiledRes * kTiledRes);  // the budget to the sample
}

TEST(AdaptiveRender, CriterionTimeIsMeasuredForEveryScheme) {
  for (const char* scheme : {"batch", "tree", "supersample"}) {
    Scene scene = make_scene("adaptive", {string_param("scheme", scheme),
                                          float_param("targetspp", 16)});
    RenderStats stats = render(scene, 2);
    EXPECT_GT(stats.criterion_seconds, 0) << scheme;
    EXPECT_GT(stats.pixel_seconds, stats.criterion_seconds) << scheme;
  }
}

// At 32x32 the budgeted tree's phases split the highest leaves of four tiles: every split on
// the edge column (4096 / 24 = 170.7, so 171 splits of the 224 that take its 32 pixels to
// depth 4), and one and two threads give the same image.
TEST(AdaptiveRender, TreeTargetSppIsSharedAmongTilesAndDeterministic) {
  std::vector<Parameter> params{string_param("scheme", "tree"), float_param("targetspp", 12)};
  Scene one = make_scene("adaptive", params, kTiledRes),
        two = make_scene("adaptive", params, kTiledRes);
  RenderStats s1 = render(one, 1), s2 = render(two, 2);
  EXPECT_EQ(s1.camera_samples, 8u * kTiledRes * kTiledRes + 171 * 24);
  EXPECT_EQ(s2.camera_samples, s1.camera_samples);
  for (int y = 0; y < kTiledRes; ++y)
    for (int x = 0; x < kTiledRes; ++x) {
      const int n = one.film->pixel_samples({x, y});
      if (x != kTiledEdgeColumn) {
        EXPECT_EQ(n, 8) << x << " " << y;
      }
      EXPECT_EQ(n, two.film->pixel_samples({x, y}));
      EXPECT_EQ(one.film->pixel_rgb({x, y}), two.film->pixel_rgb({x, y}));
    }
}

}  // namespace
}  // namespace entropic
