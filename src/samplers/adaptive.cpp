// "adaptive": samples go where a refinement criterion of the thesis (criteria/) asks for
// them. Not a pbrt-v4 plugin. The sampler wraps a base sampler ("sobol" by default) that
// supplies the sample values, pixel sample index by index, and carries the scheme's settings
// (samplers/adaptive_sampling.h) to the integrator, whose image loop decides how many samples
// each pixel gets (integrators/adaptive_render.h). Every parameter not declared here is passed
// to the criterion, so `"float delta" 0.9` reaches "ec" and a misspelt one is reported by the
// criterion registry with the criterion's valid parameters.
#include <algorithm>
#include <cmath>
#include <limits>

#include "criteria/criterion_params.h"
#include "samplers/adaptive_sampling.h"
#include "samplers/sampler.h"

namespace entropic {

namespace {

class AdaptiveSampler final : public Sampler {
 public:
  AdaptiveSampler(std::shared_ptr<Sampler> base, std::shared_ptr<const AdaptiveSampling> settings)
      : base_(std::move(base)), settings_(std::move(settings)) {}

  // The most samples a pixel can receive; the base sampler is sized for it.
  int samples_per_pixel() const override { return settings_->max_spp; }
  void start_pixel_sample(Point2i pixel, int index, int dim) override {
    base_->start_pixel_sample(pixel, index, dim);
  }
  float get_1d() override { return base_->get_1d(); }
  Point2 get_2d() override { return base_->get_2d(); }
  Point2 get_pixel_2d() override { return base_->get_pixel_2d(); }
  std::unique_ptr<Sampler> clone() const override {
    return std::make_unique<AdaptiveSampler>(std::shared_ptr<Sampler>(base_->clone()), settings_);
  }
  const AdaptiveSampling* adaptive() const override { return settings_.get(); }

 private:
  std::shared_ptr<Sampler> base_;
  std::shared_ptr<const AdaptiveSampling> settings_;
};

int read_at_least(const ParamDict& params, const char* name, int def, int min) {
  int v = params.get_int(name, def);
  if (v < min) throw_error(params.find(name)->loc, "{} must be at least {}, got {}", name, min, v);
  return v;
}

// The base sampler, sized so that every pixel sample index the scheme can ask for is valid.
std::shared_ptr<Sampler> make_base(const std::string& name, int max_spp, int seed,
                                   const Parameter* where, const ParamDict& params,
                                   const SamplerContext& ctx) {
  std::vector<Parameter> base_params;
  const FileLoc& loc = where ? where->loc : params.loc();
  auto int_param = [&](const char* n, int v) {
    base_params.push_back(Parameter{ParamType::Integer, n, {double(v)}, {}, {}, loc});
  };
  if (name == "stratified") {
    // The most square x * y grid with at least max_spp strata. A prefix of its (permuted)
    // strata is not itself stratified: prefer "sobol" for adaptive sampling.
    int x = int(std::ceil(std::sqrt(double(max_spp))));
    int y = (max_spp + x - 1) / x;
    int_param("xsamples", x);
    int_param("ysamples", y);
  } else {
    int pow2 = 1;  // sobol warns about other counts; no sample value depends on it
    while (pow2 < max_spp) pow2 *= 2;
    int_param("pixelsamples", pow2);
  }
  int_param("seed", seed);
  return sampler_registry().create(name, ParamDict(std::move(base_params), loc), ctx, loc);
}

constexpr Choice<AdaptiveScheme> kSchemes[] = {{"batch", AdaptiveScheme::Batch},
                                               {"tree", AdaptiveScheme::Tree},
                                               {"supersample", AdaptiveScheme::Supersample}};
constexpr Choice<AdaptivePreset> kPresets[] = {{"display", AdaptivePreset::Display},
                                               {"thesis", AdaptivePreset::Thesis},
                                               {"cycles", AdaptivePreset::Cycles}};
// Bases whose every prefix of a pixel's samples is well distributed, and stratified (whose
// prefixes are not, see make_base). zsobol keeps a pixel's first 4^k samples an aligned block
// of the (0,2)-sequence in every dimension (its digit shuffles permute within blocks);
// paddedsobol is not offered, since its permuted indices make a prefix a random subset.
constexpr const char* kBases[] = {"sobol", "zsobol", "stratified", "halton", "independent"};

// The display preset's threshold on its priority (display sigma / n): a pixel whose displayed
// samples spread by sigma = 0.05 stops at 100 samples.
constexpr float kDisplayEpsilon = 5e-4f;

// The display and cycles presets' first samples of a pixel: the power of two nearest to a quarter of
// the target (16 for 60 spp, 64 for 240), within [8, 64] and at most the target; 16 without
// a target. A quarter gives the pooled spreads enough samples to rank on while leaving three
// quarters of the budget to share; a power of two keeps sobol's prefix stratified, and so do
// batches of half of it.
int display_initial_samples(float target_spp) {
  if (!(target_spp > 0)) return 16;
  const int pow2 = 1 << std::clamp(int(std::lround(std::log2(target_spp / 4))), 3, 6);
  return std::max(2, std::min(pow2, int(target_spp)));
}

std::shared_ptr<Sampler> create_adaptive(const ParamDict& params, const SamplerContext& ctx) {
  auto s = std::make_shared<AdaptiveSampling>();
  s->preset = read_choice(params, "preset", "display", kPresets);
  const bool display = s->preset == AdaptivePreset::Display;
  // The display and cycles presets take their first samples and batches from the target.
  const bool from_target = s->preset != AdaptivePreset::Thesis;
  s->scheme = read_choice(params, "scheme", "batch", kSchemes);
  const std::string base = kBases[read_choice_index(params, "base", "sobol", kBases)];
  const int seed = params.get_int("seed", 0);

  switch (s->scheme) {
    case AdaptiveScheme::Batch: {
      const int initial =
          from_target ? display_initial_samples(params.get_float("targetspp", 0)) : 8;
      s->initial_samples = read_at_least(params, "initialsamples", initial, 2);
      s->batch_samples =
          read_at_least(params, "batchsamples", from_target ? std::max(1, initial / 2) : 8, 1);
      s->max_spp = read_at_least(params, "maxspp", 512, s->initial_samples);
      break;
    }
    case AdaptiveScheme::Supersample:
      s->initial_samples = read_at_least(params, "initialsamples", 8, 2);
      s->max_spp = read_at_least(params, "maxspp", 512, s->initial_samples);
      break;
    case AdaptiveScheme::Tree: {
      s->max_depth = read_at_least(params, "maxdepth", 4, 1);
      if (s->max_depth > 8)  // 4^7 leaves of a pixel is already far beyond any budget
        throw_error(params.find("maxdepth")->loc, "maxdepth must be at most 8, got {}",
                    s->max_depth);
      s->node_samples = read_at_least(params, "nodesamples", 8, 4);
      if (s->node_samples % 4 != 0)
        throw_error(params.find("nodesamples")->loc,
                    "nodesamples must be a multiple of 4 (N_r = 4 quadrants), got {}",
                    s->node_samples);
      s->max_spp = s->node_samples << (2 * (s->max_depth - 1));
      break;
    }
  }

  const Parameter* threshold = params.find("threshold");
  const Parameter* target = params.find("targetspp");
  if (threshold && target)
    throw_error(target->loc, "targetspp and threshold are mutually exclusive: a target sets the "
                             "threshold (first given at {})",
                threshold->loc.to_string());
  if (s->scheme == AdaptiveScheme::Supersample && threshold)
    throw_error(threshold->loc, "scheme 'supersample' shares a budget (targetspp) in proportion "
                                "to contrast and has no threshold");
  const int min_spp = s->scheme == AdaptiveScheme::Tree ? s->node_samples : s->initial_samples;
  if (target || s->scheme == AdaptiveScheme::Supersample) {
    // Supersampling without a target uses the thesis' ratio (8 initial, 32 on average).
    s->target_spp = params.get_float("targetspp", 0);
    if (!target) s->target_spp = 4.0f * s->initial_samples;
    if (!(s->target_spp >= min_spp && s->target_spp <= s->max_spp))
      throw_error(target ? target->loc : params.loc(),
                  "targetspp must lie between the {} samples every pixel gets and maxspp {}, "
                  "got {}",
                  min_spp, s->max_spp, s->target_spp);
  }

  const char* criterion_default = display                                 ? "cs-sqrt"
                                  : s->preset == AdaptivePreset::Cycles ? "cycles"
                                                                        : "hl-sqrt";
  const std::string name = params.get_string("criterion", criterion_default);
  const Parameter* criterion_param = params.find("criterion");
  const FileLoc& criterion_loc = criterion_param ? criterion_param->loc : params.loc();
  s->criterion = criterion_registry().create(name, params.take_undeclared(), CriterionContext{},
                                             criterion_loc);
  const bool display_batch = display && s->scheme == AdaptiveScheme::Batch;
  s->epsilon = params.get_float("threshold", display_batch ? kDisplayEpsilon
                                                           : s->criterion->epsilon());
  if (!(s->epsilon > 0))
    throw_error(threshold ? threshold->loc : params.loc(),
                "threshold must be positive (inf: never refine), got {}",
                s->epsilon);

  auto base_sampler = make_base(base, s->max_spp, seed, params.find("base"), params, ctx);
  s->base = base_sampler;
  return std::make_shared<AdaptiveSampler>(std::move(base_sampler), std::move(s));
}

const Registrar kRegistrar(
    sampler_registry(),
    PluginInfo{
        "",
        "adaptive",
        "samples where a refinement criterion asks (thesis chs. 4, 6); other parameters go to "
        "the criterion",
        {{"preset", "string", "display",
          "display: the batch scheme ranks pixels by the criterion's spread in display terms, "
          "pooled over the neighbours, / n; thesis: by the criterion's value, as published; "
          "cycles: by the criterion's largest value in the 3x3 neighbourhood"},
         {"criterion", "string", "",
          "refinement criterion (see the criterion plugins): cs-sqrt; preset thesis: hl-sqrt; "
          "preset cycles: cycles"},
         {"scheme", "string", "batch",
          "batch (ch. 6), tree (entropy quadtree, sec. 4.4) or supersample (sec. 4.3)"},
         {"base", "string", "sobol",
          "sampler of the sample values: sobol, zsobol, stratified, halton or independent"},
         {"initialsamples", "integer", "",
          "batch, supersample: first samples of every pixel, 8; display, cycles batch: the "
          "power of two nearest targetspp / 4 in [8, 64] (16 without a target)"},
         {"batchsamples", "integer", "",
          "batch: samples added per refinement, 8; display, cycles: initialsamples / 2"},
         {"maxspp", "integer", "512",
          "batch, supersample: most samples of a pixel (tree: nodesamples * 4^(maxdepth-1))"},
         {"maxdepth", "integer", "4", "tree: deepest level (1 = the pixel)"},
         {"nodesamples", "integer", "8", "tree: samples per node N_s^r, a multiple of 4"},
         {"threshold", "float", "",
          "refine iff criterion value >= threshold; default: the criterion's epsilon "
          "(display batch: 5e-4 on display sigma / n)"},
         {"targetspp", "float", "",
          "average samples per pixel to reach (+-2%) instead of a threshold; supersample "
          "default: 4 * initialsamples"},
         {"seed", "integer", "0", "seed of the base sampler"}}},
    create_adaptive);

}  // namespace

}  // namespace entropic
