#include "builder/overrides.h"

#include <cmath>

#include "builder/cli_parameter.h"
#include "builder/integrator_overrides.h"
#include "criteria/criterion.h"
#include "samplers/sampler.h"

namespace entropic {

namespace {

constexpr int kDefaultSpp = 16;  // pbrt-v4's default pixelsamples
constexpr int kDefaultStrata = 4;

// How a sampler plugin is told its samples per pixel.
enum class SppParams { PixelSamples, Strata, TargetSpp };

const Parameter* numeric(const ParamDict& params, const std::string& name) {
  const Parameter* p = params.find(name);
  return p && !p->numbers.empty() ? p : nullptr;
}

int int_param(const ParamDict& params, const std::string& name, int def) {
  const Parameter* p = numeric(params, name);
  return p ? int(p->numbers[0]) : def;
}

// The registered name behind a name or alias; the name itself if no plugin has it (the
// builder reports that at the Sampler directive).
std::string canonical_sampler(const std::string& name) {
  const PluginInfo* info = sampler_registry().info(name);
  return info ? info->name : name;
}

bool is_adaptive(const std::string& sampler) { return canonical_sampler(sampler) == "adaptive"; }

SppParams spp_params(const SceneEntity& sampler) {
  std::string name = canonical_sampler(sampler.name);
  if (name == "stratified") return SppParams::Strata;
  if (name == "adaptive") return SppParams::TargetSpp;
  return SppParams::PixelSamples;
}

// The stratified sampler has no pixelsamples: split a count into the most square xsamples x
// ysamples with the same product, as pbrt-v4 does for its --spp flag.
void set_stratified_spp(ParamDict& params, int spp) {
  int y = int(std::sqrt(double(spp)));
  while (spp % y) --y;
  params.set_int("xsamples", spp / y);
  params.set_int("ysamples", y);
}

// A target average replaces a refinement threshold, and vice versa.
void set_target_spp(ParamDict& params, float spp) {
  params.set_float("targetspp", spp);
  params.remove("threshold");
}

void set_spp(SceneEntity& sampler, float spp) {
  switch (spp_params(sampler)) {
    case SppParams::Strata:
      set_stratified_spp(sampler.params, std::max(1, int(std::lround(spp))));
      return;
    case SppParams::TargetSpp:
      set_target_spp(sampler.params, spp);
      return;
    case SppParams::PixelSamples:
      sampler.params.set_int("pixelsamples", std::max(1, int(std::lround(spp))));
      return;
  }
}

// The adaptive sampler's average samples per pixel: targetspp, its declared default, or 0 when
// a threshold decides instead.
float target_spp(const SceneEntity& sampler) {
  if (const Parameter* p = numeric(sampler.params, "targetspp")) return float(p->numbers[0]);
  if (sampler.params.has("threshold")) return 0;
  const ParamSpec* spec = declared_param(sampler_registry().info(sampler.name), "targetspp");
  return spec && !spec->default_value.empty() ? std::stof(spec->default_value) : 0;
}

float requested_samples(const SceneEntity& sampler) {
  switch (spp_params(sampler)) {
    case SppParams::Strata:
      return float(int_param(sampler.params, "xsamples", kDefaultStrata) *
                   int_param(sampler.params, "ysamples", kDefaultStrata));
    case SppParams::TargetSpp:
      return target_spp(sampler);
    case SppParams::PixelSamples:
      break;
  }
  return float(int_param(sampler.params, "pixelsamples", kDefaultSpp));
}

// Samplers whose every prefix of pixel samples is well distributed, so that a pixel that stops
// early still has stratified samples (a permuted stratified grid's prefix is random).
bool prefix_stratified(const std::string& sampler) {
  const std::string name = canonical_sampler(sampler);
  return name == "sobol" || name == "halton";
}

// --sampler: keep the parameters the new plugin declares with the same type, and the count.
// A sampler that wraps a base sampler (adaptive) gets the old one as its base if the old one
// is prefix-stratified; otherwise the wrapper's default base (sobol) stays.
void switch_sampler(SceneEntity& sampler, const std::string& name) {
  FileLoc cli;
  const PluginInfo* info = sampler_registry().info(name);
  if (!info)
    throw_error(cli, "--sampler: unknown sampler '{}'; available: {}", name,
                sampler_registry().names());
  float spp = requested_samples(sampler);
  std::string old_name = sampler.name;
  sampler.params = declared_params(sampler.params, info);
  sampler.name = name;
  if (spp > 0) set_spp(sampler, spp);
  if (!old_name.empty() && declared_param(info, "base") && prefix_stratified(old_name))
    sampler.params.set_string("base", old_name);
}

// --criterion: parameters the adaptive sampler forwarded to the old criterion survive only if
// the new one declares them too.
void switch_criterion(SceneEntity& sampler, const std::string& name) {
  FileLoc cli;
  const PluginInfo* criterion = criterion_registry().info(name);
  if (!criterion)
    throw_error(cli, "--criterion: unknown criterion '{}'; available: {}", name,
                criterion_registry().names());
  const PluginInfo* adaptive = sampler_registry().info(sampler.name);
  std::vector<Parameter> kept;
  for (const Parameter& p : sampler.params.parameters())
    if (declared_param(adaptive, p.name) || declared_param(criterion, p.name)) kept.push_back(p);
  sampler.params = ParamDict(std::move(kept), sampler.params.loc());
  sampler.params.set_string("criterion", name);
}

// The first adaptive-only flag given, for the error when the sampler is not adaptive.
const char* adaptive_flag(const SceneOverrides& o) {
  if (o.criterion) return "--criterion";
  if (o.scheme) return "--scheme";
  if (o.threshold) return "--threshold";
  if (o.targetspp) return "--targetspp";
  return nullptr;
}

void apply_sampler_overrides(SceneEntity& sampler, const SceneOverrides& o) {
  FileLoc cli;
  if (o.spp && *o.spp < 1) throw_error(cli, "--spp must be at least 1");
  if (o.sampler) switch_sampler(sampler, *o.sampler);

  if (const char* flag = adaptive_flag(o); flag && !is_adaptive(sampler.name))
    throw_error(cli, "{} sets a parameter of the adaptive sampler, which the scene does not use "
                "(add --sampler adaptive)", flag);
  if (o.threshold && o.targetspp)
    throw_error(cli, "--threshold and --targetspp exclude each other");
  if (o.spp && o.targetspp)
    throw_error(cli, "--spp and --targetspp both set the adaptive sampler's targetspp");
  if (o.threshold && o.spp)
    throw_error(cli, "--threshold and --spp exclude each other (--spp sets the adaptive "
                "sampler's targetspp)");
  if (o.threshold && !(*o.threshold > 0))
    throw_error(cli, "--threshold must be positive (inf: never refine)");
  if (o.targetspp && !(*o.targetspp >= 1 && std::isfinite(*o.targetspp)))
    throw_error(cli, "--targetspp must be at least 1");

  if (o.criterion) switch_criterion(sampler, *o.criterion);
  if (o.scheme) sampler.params.set_string("scheme", *o.scheme);
  if (o.threshold) {
    sampler.params.set_float("threshold", *o.threshold);
    sampler.params.remove("targetspp");
  }

  std::optional<float> spp;
  if (o.spp) spp = float(*o.spp);
  if (o.targetspp) spp = *o.targetspp;
  // --quick divides the sample count; a threshold-driven adaptive render has none to divide.
  if (o.quick && !spp && requested_samples(sampler) > 0) spp = requested_samples(sampler);
  if (o.quick && spp) spp = std::max(1.0f, std::floor(*spp / 16));
  if (spp) set_spp(sampler, *spp);

  if (o.seed) sampler.params.set_int("seed", *o.seed);
}

void apply_film_overrides(SceneDescription& d, const SceneOverrides& o) {
  FileLoc cli;
  std::optional<std::array<int, 2>> res = o.resolution;
  if (res && ((*res)[0] < 1 || (*res)[1] < 1)) throw_error(cli, "--resolution must be positive");
  if (o.quick) {
    std::array<int, 2> r = res.value_or(std::array<int, 2>{
        int_param(d.film.params, "xresolution", 1280), int_param(d.film.params, "yresolution", 720)});
    res = std::array<int, 2>{std::max(1, r[0] / 4), std::max(1, r[1] / 4)};
  }
  if (res) {
    d.film.params.set_int("xresolution", (*res)[0]);
    d.film.params.set_int("yresolution", (*res)[1]);
    // Pixel bounds refer to the old resolution; a crop window still makes sense.
    d.film.params.remove("pixelbounds");
  }
  if (o.cropwindow) {
    const auto& c = *o.cropwindow;
    if (!(c[0] >= 0 && c[0] < c[1] && c[1] <= 1 && c[2] >= 0 && c[2] < c[3] && c[3] <= 1))
      throw_error(cli, "--cropwindow needs 0 <= x0 < x1 <= 1 and 0 <= y0 < y1 <= 1");
    d.film.params.set_floats("cropwindow", {c[0], c[1], c[2], c[3]});
    d.film.params.remove("pixelbounds");
  }
  if (o.outfile) d.film.params.set_string("filename", *o.outfile);
  if (o.maps) d.film.params.set(Parameter{ParamType::Bool, "writemaps", {}, {}, {true}, cli});
}

}  // namespace

int requested_spp(const SceneDescription& d) { return int(std::lround(requested_samples(d.sampler))); }

void apply_overrides(SceneDescription& d, const SceneOverrides& o) {
  apply_sampler_overrides(d.sampler, o);
  apply_film_overrides(d, o);
  apply_integrator_overrides(d.integrator, o);
  apply_param_overrides(d, o.params);
  if (o.diffuse_only) d.diffuse_only = true;
}

}  // namespace entropic
