// "paddedsobol": pbrt-v4's PaddedSobolSampler. Each pixel's samples are the first points of
// the Sobol' (0,2)-sequence, so every 1D and 2D dimension of a pixel is stratified like a
// (0,m,2)-net whatever the others do; dimensions are decorrelated ("padded") by permuting the
// sample index and scrambling the values with a hash of (pixel, dimension, seed), instead of
// walking one high-dimensional sequence as "sobol" does.
#include <array>

#include "core/rng.h"
#include "samplers/permutation.h"
#include "samplers/sampler.h"
#include "samplers/sampler_params.h"
#include "samplers/sobol_02.h"

namespace entropic {
namespace {

class PaddedSobolSampler final : public Sampler {
 public:
  PaddedSobolSampler(int spp, Randomization randomization, int seed)
      : spp_(spp), randomization_(randomization), seed_(uint64_t(seed)) {}
  int samples_per_pixel() const override { return spp_; }

  void start_pixel_sample(Point2i pixel, int index, int dim) override {
    pixel_ = pixel, index_ = uint32_t(index), dimension_ = dim;
  }

  float get_1d() override {
    uint64_t hash = dimension_hash(dimension_++);
    return sobol_02_sample(0, permuted_index(hash), randomization_, uint32_t(hash >> 32));
  }

  Point2 get_2d() override {
    uint64_t hash = dimension_hash(dimension_);
    dimension_ += 2;
    uint32_t index = permuted_index(hash);
    return {sobol_02_sample(0, index, randomization_, uint32_t(hash)),
            sobol_02_sample(1, index, randomization_, uint32_t(hash >> 32))};
  }

  std::unique_ptr<Sampler> clone() const override {
    return std::make_unique<PaddedSobolSampler>(*this);
  }

 private:
  uint64_t dimension_hash(int dimension) const {
    return hash_values({uint64_t(uint32_t(pixel_.x)), uint64_t(uint32_t(pixel_.y)),
                        uint64_t(dimension), seed_});
  }
  // The pixel's sample index shuffled per dimension, so dimensions pair up differently.
  uint32_t permuted_index(uint64_t hash) const {
    return permutation_element(index_, uint32_t(spp_), uint32_t(hash));
  }

  int spp_;
  Randomization randomization_;
  uint64_t seed_;
  Point2i pixel_{0, 0};
  uint32_t index_ = 0;
  int dimension_ = 0;
};

const Registrar kRegistrar(
    sampler_registry(),
    PluginInfo{"",
               "paddedsobol",
               "Per-pixel Sobol' (0,2)-sequence, dimensions padded by hashed permutations",
               {{"pixelsamples", "integer", "16", "samples per pixel (best a power of two)"},
                {"randomization", "string", "fastowen", "fastowen, owen, permutedigits or none"},
                {"seed", "integer", "0", "seed of the permutations and scrambles"}}},
    [](const ParamDict& params, const SamplerContext&) -> std::shared_ptr<Sampler> {
      int spp = read_power_of_two_pixel_samples(params, "paddedsobol");
      Randomization r = read_randomization(params, "paddedsobol", kSobol02Randomizations);
      return std::make_shared<PaddedSobolSampler>(spp, r, params.get_int("seed", 0));
    });

}  // namespace
}  // namespace entropic
