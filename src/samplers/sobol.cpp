// "sobol": the global Sobol' sequence (Joe & Kuo direction numbers, see sobol_matrices.h)
// mapped to pixels as pbrt-v4's SobolSampler does (see sobol_index.h), so the whole image is
// one low-discrepancy point set. Chosen over a per-pixel scrambled (0,2)-sequence ("zsobol"-
// like, which stratifies each pixel's samples better in every dimension) because it is what
// pbrt-v4 scenes asking for "sobol" get; the values are not bit-identical to pbrt-v4's, whose
// scrambling hashes differ. The film position (dimensions 0 and 1) is not randomised; the
// other dimensions are, by a per-dimension scramble drawn from the seed: fast Owen (default,
// Burley 2020), exact Owen, xor (a random digital shift) or none.
#include <array>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "samplers/binary_scrambling.h"
#include "samplers/sampler.h"
#include "samplers/sampler_params.h"
#include "samplers/sobol_index.h"
#include "samplers/sobol_matrices.h"

namespace entropic {

namespace {

std::shared_ptr<const std::vector<uint32_t>> make_scramble_seeds(uint64_t seed_hash) {
  auto seeds = std::make_shared<std::vector<uint32_t>>(kSobolDimensions);
  for (int d = 0; d < kSobolDimensions; ++d)
    (*seeds)[d] = uint32_t(mix_bits(seed_hash ^ uint64_t(d)));
  return seeds;
}

class SobolSampler final : public Sampler {
 public:
  SobolSampler(int spp, Point2i resolution, Randomization randomization, int seed)
      : spp_(spp),
        randomization_(randomization),
        indexer_(resolution),
        matrices_(sobol_matrices()),
        tables_(randomization == Randomization::FastOwen ? sobol_reversed_byte_tables()
                                                         : sobol_byte_tables()),
        scramble_seeds_(make_scramble_seeds(hash_values({uint64_t(seed)}))),
        seeds_(scramble_seeds_->data()) {}
  int samples_per_pixel() const override { return spp_; }

  void start_pixel_sample(Point2i pixel, int index, int dim) override {
    sobol_index_ = indexer_.index(pixel, uint64_t(index));
    dimension_ = std::max(2, dim);
  }

  float get_1d() override {
    if (dimension_ >= kSobolDimensions) dimension_ = 2;
    return sample_dimension(dimension_++);
  }

  Point2 get_2d() override {
    if (dimension_ + 1 >= kSobolDimensions) dimension_ = 2;
    int dim = dimension_;
    dimension_ += 2;
    return {sample_dimension(dim), sample_dimension(dim + 1)};
  }

  Point2 get_pixel_2d() override { return indexer_.pixel_offset(sobol_index_); }

  std::unique_ptr<Sampler> clone() const override { return std::make_unique<SobolSampler>(*this); }

 private:
  // The default randomisation of the tabulated dimensions, which paths use, is kept small
  // enough to inline; the tables then hold the reversed bits fast Owen scrambling starts from.
  float sample_dimension(int dim) const {
    if (randomization_ == Randomization::FastOwen && dim < kSobolTabulatedDimensions)
      return fixed_point_to_float(fast_owen_scramble_reversed(
          sobol_bits_tabulated(sobol_index_, tables_ + size_t(dim) * 8 * 256), seeds_[dim]));
    return sample_other_dimension(dim);
  }

  float sample_other_dimension(int dim) const {
    uint32_t v = dim < kSobolTabulatedDimensions
                     ? sobol_bits_tabulated(sobol_index_, tables_ + size_t(dim) * 8 * 256)
                     : sobol_bits(sobol_index_, matrices_ + size_t(dim) * kSobolMatrixColumns);
    return fixed_point_to_float(scramble(v, seeds_[dim]));
  }

  uint32_t scramble(uint32_t v, uint32_t seed) const {
    switch (randomization_) {
      case Randomization::FastOwen:
        return fast_owen_scramble(v, seed);
      case Randomization::Owen:
        return owen_scramble(v, seed);
      case Randomization::Xor:
        return xor_scramble(v, seed);
      default:
        return v;
    }
  }

  int spp_;
  Randomization randomization_;
  SobolPixelIndexer indexer_;
  const uint32_t* matrices_;
  const uint32_t* tables_;  // sobol_reversed_byte_tables() for fast Owen, else sobol_byte_tables()
  // Per-dimension scrambling seeds, hashed once instead of at every sample; clones share them.
  std::shared_ptr<const std::vector<uint32_t>> scramble_seeds_;
  const uint32_t* seeds_;  // scramble_seeds_->data()
  uint64_t sobol_index_ = 0;
  int dimension_ = 2;
};

constexpr std::array<RandomizationName, 4> kRandomizations{{
    {"fastowen", Randomization::FastOwen},
    {"owen", Randomization::Owen},
    {"xor", Randomization::Xor},
    {"none", Randomization::None},
}};

const Registrar kRegistrar(
    sampler_registry(),
    PluginInfo{"",
               "sobol",
               "Sobol' low-discrepancy sequence, scaled to the film resolution",
               {{"pixelsamples", "integer", "16", "samples per pixel (best a power of two)"},
                {"randomization", "string", "fastowen", "fastowen, owen, xor or none"},
                {"seed", "integer", "0", "seed of the scrambling"}}},
    [](const ParamDict& params, const SamplerContext& ctx) -> std::shared_ptr<Sampler> {
      int spp = read_power_of_two_pixel_samples(params, "sobol");
      Randomization r = read_randomization(params, "sobol", kRandomizations);
      return std::make_shared<SobolSampler>(spp, ctx.film_resolution, r, params.get_int("seed", 0));
    });

}  // namespace

}  // namespace entropic
