// entropic against pbrt-v4's own renders of five small scenes: test/data/pbrt-v4/ holds each
// scene and pbrt-v4's float EXR image of it (README.md there says how they were made).
//
// The bounds. Pixel i of the difference d = entropic - pbrt-v4 has expectation b_i (the bias
// between the renderers, 0 where they agree) and variance v_i = s_i^2 / n + t_i^2 / N, for n
// samples per pixel here and N = 1024 (4096 for the furnace) in pbrt-v4's image, s_i and t_i
// being the two renderers' deviations per sample. t is not s, so v cannot be predicted from
// entropic's noise: pbrt-v4 samples wavelengths, and in interface.pbrt its path integrator
// lights the floor by BSDF sampling alone (its shadow rays stop at the quad), which makes its
// 1024-spp image there noisier than entropic's at 32 spp. So v is measured from d itself: in a
// block of k pixels (16 x 16; 8 x 8 in the 32 x 32 furnace) v is nearly constant and the
// pixels' noise independent, so the scatter q^2 of the block's differences estimates v, and
// the block's mean difference m has variance v / k.
// - Mean: each channel's image mean within 1% of pbrt-v4's. The standard error of the
//   relative difference, sqrt(sum (d_i - mean d)^2) / sum pbrt_i, must be at most 0.25%, so
//   that 1% is at least 4 standard errors (the sample counts below are chosen for it:
//   measured 0.01-0.17%).
// - Per pixel: if the expectations agree, E[sum m^2] = sum v / k = E[sum q^2 / k] over the
//   blocks and channels, whatever the distribution of the noise (fireflies included), so the
//   dispersion D = sum m^2 / sum (q^2 / k) has expectation 1 (a little less: low-discrepancy
//   samples make neighbouring pixels' errors anticorrelated; measured 0.3-1.7 over six seeds).
//   A bias adds sum b^2 to the numerator: D <= 3 lets through biases of at most sqrt(2) block
//   standard errors, root-mean-square over the image (in materials.pbrt, where a pixel's
//   deviation is 19% of the mean at 64 spp, 1.7% of the mean pixel value).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render_helpers.h"

namespace entropic::test {
namespace {

std::string data_path(const std::string& file) {
  return std::string(ENTROPIC_SOURCE_DIR) + "/test/data/pbrt-v4/" + file;
}

// A scene of test/data/pbrt-v4/ at `spp` samples per pixel, by its own integrator or another.
Image render(const std::string& scene, int spp, const std::string& integrator = "") {
  SceneDescription d = read_scene_file(data_path(scene + ".pbrt"));
  d.sampler.params.set_int("pixelsamples", spp);
  if (!integrator.empty()) d.integrator.name = integrator;
  return render_description(d);
}

// Pixels [x0, x1) x [y0, y1), whole blocks.
struct Region {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

double pixel_difference(const Image& ours, const Image& pbrt, int x, int y, int c) {
  return double(ours.at(x, y, c)) - pbrt.at(x, y, c);
}

struct MeanDifference {
  double relative = 0;        // entropic's channel mean over pbrt-v4's, minus 1
  double standard_error = 0;  // of `relative`
};

MeanDifference mean_difference(const Image& ours, const Image& pbrt, int c) {
  double sum = 0, sum2 = 0, sum_pbrt = 0;
  for (int y = 0; y < pbrt.height(); ++y)
    for (int x = 0; x < pbrt.width(); ++x) {
      double d = pixel_difference(ours, pbrt, x, y, c);
      sum += d;
      sum2 += d * d;
      sum_pbrt += pbrt.at(x, y, c);
    }
  double n = double(pbrt.width()) * pbrt.height();
  return {sum / sum_pbrt, std::sqrt(sum2 - sum * sum / n) / sum_pbrt};
}

// D above, over the blocks of `block` x `block` pixels outside `excluded`.
double dispersion(const Image& ours, const Image& pbrt, int block, Region excluded) {
  const int k = block * block;
  double means2 = 0, mean_variances = 0;
  for (int by = 0; by + block <= pbrt.height(); by += block)
    for (int bx = 0; bx + block <= pbrt.width(); bx += block)
      for (int c = 0; c < 3 && !excluded.contains(bx, by); ++c) {
        double sum = 0, sum2 = 0;
        for (int y = by; y < by + block; ++y)
          for (int x = bx; x < bx + block; ++x) {
            double d = pixel_difference(ours, pbrt, x, y, c);
            sum += d;
            sum2 += d * d;
          }
        double m = sum / k;
        means2 += m * m;
        mean_variances += (sum2 - k * m * m) / (k - 1) / k;
      }
  return means2 / mean_variances;
}

void expect_matches_pbrt(const std::string& scene, int spp, int block, Region excluded = {},
                         const std::string& integrator = "") {
  SCOPED_TRACE(scene + (integrator.empty() ? "" : " with " + integrator));
  Image pbrt = read_image(data_path(scene + ".exr"));
  Image ours = render(scene, spp, integrator);
  for (int c = 0; c < 3; ++c) {
    MeanDifference m = mean_difference(ours, pbrt, c);
    EXPECT_LE(m.standard_error, 0.0025) << "channel " << c;
    EXPECT_NEAR(m.relative, 0, 0.01) << "channel " << c;
  }
  EXPECT_LE(dispersion(ours, pbrt, block, excluded), 3);
}

// A diffuse floor lit by a disk light through an "interface" quad (mean 0.0671).
TEST(PbrtV4, InterfaceQuadLetsTheLightThrough) { expect_matches_pbrt("interface", 32, 16); }

// Inside a closed emitting sphere of albedo 0.8: 5 everywhere, from paths of every length.
TEST(PbrtV4, ClosedFurnaceCountsEveryBounce) { expect_matches_pbrt("furnace", 256, 8); }

// A light of three triangles of very different sizes and a small bright quad: the light
// selection probabilities in MIS.
TEST(PbrtV4, LightsOfVeryDifferentSizesAndPowers) { expect_matches_pbrt("multilight", 32, 16); }

// Diffuse, coated-diffuse, two conductors and a rough dielectric. The coated sphere's blocks
// (pixels x 96-127, y 32-63) are left out of the dispersion: pbrt-v4's LayeredBxDF::f()
// weights the connection that leaves the base through a rough coat with the density of the
// coat's sample from the inside direction instead of towards it (exitInterface.PDF(-w, wi)), so
// its two MIS weights do not sum to 1, and its sphere is 3-5% brighter than entropic's;
// entropic's weights keep f() equal to what sample_f() draws (coated_diffuse_test.cpp's
// SampledWeightsMatchEvaluation fails with pbrt-v4's weight). The named metal spectra shift
// the conductors' colours by about 1% (Fresnel per channel here, per wavelength in pbrt-v4):
// below the noise.
TEST(PbrtV4, GreyMaterials) { expect_matches_pbrt("materials", 64, 16, {96, 128, 32, 64}); }

// volpath on the same scenes (they have no media; pbrt-v4's volpath and path render them
// alike): the same bounds, though volpath weighs light and BSDF samples by the balance
// heuristic where path uses the power heuristic.
TEST(PbrtV4, VolPathMatchesOnScenesWithoutMedia) {
  expect_matches_pbrt("interface", 32, 16, {}, "volpath");
  expect_matches_pbrt("furnace", 256, 8, {}, "volpath");
  expect_matches_pbrt("multilight", 32, 16, {}, "volpath");
  expect_matches_pbrt("materials", 64, 16, {96, 128, 32, 64}, "volpath");
}

// The Cornell box's saturated walls: pbrt-v4 turns each RGB reflectance and the light's RGB into
// smooth spectra and multiplies those, which is not the product of the RGB values, the less so
// the more bounces between coloured walls a path takes. The channel means differ by 0.5-0.7%
// (R, G) and 3.9% (B); per block, the red channel on the green wall by 20%, the blue channel on
// the red wall several times over (tiny values), the red wall's luminance by 12%. So this
// scene alone is compared loosely, channel means within 5% and the luminance of every
// 16 x 16 block within 15%, which still catches mistakes of geometry or camera (a mirrored
// image swaps the red and green walls, whose luminances differ by a factor of two).
TEST(PbrtV4, CornellBoxWithinTheSpectralDifferences) {
  Image pbrt = read_image(data_path("cornell-box.exr"));
  Image ours = render("cornell-box", 32);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean_difference(ours, pbrt, c).relative, 0, 0.05) << c;
  constexpr int kBlock = 16;
  for (int by = 0; by < pbrt.height(); by += kBlock)
    for (int bx = 0; bx < pbrt.width(); bx += kBlock) {
      double ours_sum = 0, pbrt_sum = 0;
      for (int y = by; y < by + kBlock; ++y)
        for (int x = bx; x < bx + kBlock; ++x) {
          ours_sum += ours.rgb_at(x, y).luminance();
          pbrt_sum += pbrt.rgb_at(x, y).luminance();
        }
      EXPECT_NEAR(ours_sum / pbrt_sum, 1, 0.15) << "block at " << bx << ", " << by;
    }
}

}  // namespace
}  // namespace entropic::test
