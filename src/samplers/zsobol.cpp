// "zsobol": pbrt-v4's ZSobolSampler (Ahmed & Wonka 2020, "Screen-Space Blue-Noise Diffusion of
// Monte Carlo Sampling Error via Hierarchical Ordering of Pixels"), pbrt-v4's default sampler.
// Pixels are laid out along the Morton (Z) curve, each taking the next 2^log2(spp) points of
// the Sobol' (0,2)-sequence, and the base-4 digits of that global index are shuffled per
// dimension, each digit by one of the 24 permutations of {0,1,2,3} chosen by a hash of the
// digits above it. A pixel's samples therefore stay an aligned block of the (0,2)-sequence
// (a (0,m,2)-net in every dimension pair), neighbouring pixels' blocks together too, while
// the pairing of dimensions and the order of pixels along the curve are randomised.
#include <algorithm>
#include <array>
#include <bit>
#include <vector>

#include "core/rng.h"
#include "samplers/sampler.h"
#include "samplers/sampler_params.h"
#include "samplers/sobol_02.h"

namespace entropic {
namespace {

// The 24 permutations of four digits, in lexicographic order.
using DigitPermutations = std::array<std::array<uint8_t, 4>, 24>;
const DigitPermutations& digit_permutations() {
  static const DigitPermutations table = [] {
    DigitPermutations t{};
    std::array<uint8_t, 4> p{0, 1, 2, 3};
    for (auto& row : t) {
      row = p;
      std::next_permutation(p.begin(), p.end());
    }
    return t;
  }();
  return table;
}

// Interleaves the bits of x (even positions) and y (odd positions).
uint64_t morton_2d(uint32_t x, uint32_t y) {
  auto spread = [](uint64_t v) {
    v &= 0xffffffffu;
    v = (v | (v << 16)) & 0x0000ffff0000ffffull;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
    v = (v | (v << 2)) & 0x3333333333333333ull;
    v = (v | (v << 1)) & 0x5555555555555555ull;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

int ceil_log2(uint32_t v) { return v <= 1 ? 0 : int(std::bit_width(v - 1)); }

class ZSobolSampler final : public Sampler {
 public:
  ZSobolSampler(int spp, Point2i resolution, Randomization randomization, int seed)
      : spp_(spp), randomization_(randomization), seed_(uint64_t(seed)),
        log2_spp_(ceil_log2(uint32_t(spp))),
        base4_digits_(ceil_log2(uint32_t(std::max(resolution.x, resolution.y))) +
                      (log2_spp_ + 1) / 2),
        permutations_(&digit_permutations()) {}
  int samples_per_pixel() const override { return spp_; }

  void start_pixel_sample(Point2i pixel, int index, int dim) override {
    const uint64_t pixel_index = morton_2d(uint32_t(pixel.x), uint32_t(pixel.y));
    if (pixel_index != cached_pixel_) cached_pixel_ = pixel_index, ++pixel_stamp_;
    morton_index_ = (pixel_index << log2_spp_) | uint64_t(index);
    dimension_ = dim;
  }

  float get_1d() override {
    uint64_t index = sample_index();
    ++dimension_;
    uint64_t hash = hash_values({uint64_t(dimension_), seed_});
    return sobol_02_sample(0, index, randomization_, uint32_t(hash));
  }

  Point2 get_2d() override {
    uint64_t index = sample_index();
    dimension_ += 2;
    uint64_t hash = hash_values({uint64_t(dimension_), seed_});
    return {sobol_02_sample(0, index, randomization_, uint32_t(hash)),
            sobol_02_sample(1, index, randomization_, uint32_t(hash >> 32))};
  }

  std::unique_ptr<Sampler> clone() const override { return std::make_unique<ZSobolSampler>(*this); }

 private:
  // The Morton index with each base-4 digit permuted by a hash of the digits above it and the
  // dimension; with an odd log2(spp) the lowest digit is binary and gets a random flip.
  // The digits above the sample index's bits depend only on the pixel and the dimension, so
  // they are permuted once per pixel and dimension (a pixel's samples are traced together);
  // only the digits of the sample index are permuted at every sample.
  uint64_t sample_index() {
    bool binary_last = log2_spp_ & 1;
    int last = binary_last ? 1 : 0;
    const int first_pixel_digit = (log2_spp_ + last) / 2;  // its shift is log2_spp_
    if (size_t(dimension_) >= pixel_digits_.size()) {
      pixel_digits_.resize(size_t(dimension_) + 1, 0);
      pixel_digits_stamp_.resize(size_t(dimension_) + 1, ~0u);
    }
    uint64_t& high = pixel_digits_[size_t(dimension_)];
    if (pixel_digits_stamp_[size_t(dimension_)] != pixel_stamp_) {
      high = permuted_digits(base4_digits_ - 1, first_pixel_digit, last);
      pixel_digits_stamp_[size_t(dimension_)] = pixel_stamp_;
    }
    uint64_t index = high | permuted_digits(first_pixel_digit - 1, last, last);
    if (binary_last) {
      uint64_t flip = mix_bits((morton_index_ >> 1) ^ (0x55555555ull * uint64_t(dimension_))) & 1;
      index |= (morton_index_ & 1) ^ flip;
    }
    return index;
  }

  // Base-4 digits from..to (downwards) of the Morton index, each permuted by a hash of the
  // digits above it and the dimension, in place.
  uint64_t permuted_digits(int from, int to, int last) const {
    uint64_t index = 0;
    for (int i = from; i >= to; --i) {
      int shift = 2 * i - last;
      uint64_t digit = (morton_index_ >> shift) & 3;
      uint64_t higher = morton_index_ >> (shift + 2);
      int p = int((mix_bits(higher ^ (0x55555555ull * uint64_t(dimension_))) >> 24) % 24);
      index |= uint64_t((*permutations_)[size_t(p)][digit]) << shift;
    }
    return index;
  }

  int spp_;
  Randomization randomization_;
  uint64_t seed_;
  int log2_spp_, base4_digits_;
  const DigitPermutations* permutations_;
  uint64_t morton_index_ = 0;
  int dimension_ = 0;
  // Per dimension: the permuted digits above the sample index's, valid for the pixel whose
  // stamp they carry (the stamp changes with the pixel).
  uint64_t cached_pixel_ = ~0ull;
  uint32_t pixel_stamp_ = 0;
  std::vector<uint64_t> pixel_digits_;
  std::vector<uint32_t> pixel_digits_stamp_;
};

const Registrar kRegistrar(
    sampler_registry(),
    PluginInfo{"",
               "zsobol",
               "Sobol' (0,2)-sequence along a Morton curve of pixels, with shuffled digits "
               "(pbrt-v4's default)",
               {{"pixelsamples", "integer", "16", "samples per pixel (best a power of two)"},
                {"randomization", "string", "fastowen", "fastowen, owen, permutedigits or none"},
                {"seed", "integer", "0", "seed of the scrambles"}}},
    [](const ParamDict& params, const SamplerContext& ctx) -> std::shared_ptr<Sampler> {
      int spp = read_power_of_two_pixel_samples(params, "zsobol");
      Randomization r = read_randomization(params, "zsobol", kSobol02Randomizations);
      return std::make_shared<ZSobolSampler>(spp, ctx.film_resolution, r, params.get_int("seed", 0));
    });

}  // namespace
}  // namespace entropic
