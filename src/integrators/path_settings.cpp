#include "integrators/path_settings.h"

#include <algorithm>

#include "core/error.h"

namespace entropic {

ParamSpec max_depth_param() {
  return {"maxdepth", "integer", "5", "maximum number of scattering events"};
}

int read_max_depth(const ParamDict& params) {
  int max_depth = params.get_int("maxdepth", 5);
  if (max_depth < 0) throw_error(params.find("maxdepth")->loc, "'maxdepth' must be >= 0");
  return max_depth;
}

std::vector<ParamSpec> path_tracer_params() {
  return {max_depth_param(),
          {"lightsampler", "string", "bvh",
           "how lights are chosen: uniform, power, or bvh (by each light's estimated contribution "
           "at the point lit)"},
          {"regularize", "bool", "false",
           "roughen near-specular BSDFs after the first non-specular bounce (biased; finds "
           "caustics of point lights)"}};
}

PathSettings read_path_settings(const ParamDict& params) {
  PathSettings s;
  s.max_depth = read_max_depth(params);
  s.light_sampler = params.get_string("lightsampler", "bvh");
  if (s.light_sampler != "uniform" && s.light_sampler != "power" && s.light_sampler != "bvh")
    throw_error(params.find("lightsampler")->loc,
                "unknown light sampler '{}'; valid: uniform, power, bvh", s.light_sampler);
  s.regularize = params.get_bool("regularize", false);
  return s;
}

bool survives_russian_roulette(const RGB& rr_beta, int depth, Sampler& sampler, RGB& beta) {
  if (rr_beta.max_component() < 1 && depth > 1) {
    float q = std::max(0.0f, 1 - rr_beta.max_component());
    if (sampler.get_1d() < q) return false;
    beta = beta / (1 - q);
  }
  return true;
}

}  // namespace entropic
