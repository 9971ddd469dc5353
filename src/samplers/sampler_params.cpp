#include "samplers/sampler_params.h"

#include <vector>

namespace entropic {

int read_pixel_samples(const ParamDict& params) {
  int spp = params.get_int("pixelsamples", 16);
  if (spp < 1)
    throw_error(params.find("pixelsamples")->loc, "pixelsamples must be at least 1, got {}", spp);
  return spp;
}

int read_power_of_two_pixel_samples(const ParamDict& params, const std::string& sampler) {
  int spp = read_pixel_samples(params);
  if ((spp & (spp - 1)) != 0)
    warn(params.find("pixelsamples")->loc,
         "{}: {} samples per pixel is not a power of two; the pixel's samples will be less "
         "well stratified",
         sampler, spp);
  return spp;
}

Randomization read_randomization(const ParamDict& params, const std::string& sampler,
                                 std::span<const RandomizationName> valid) {
  std::string name = params.get_string("randomization", valid.front().name);
  std::vector<std::string> names;
  for (const RandomizationName& r : valid) {
    if (name == r.name) return r.value;
    names.push_back(r.name);
  }
  throw_error(params.find("randomization")->loc,
              "unknown randomization '{}' for sampler '{}'; valid values: {}", name, sampler,
              fmt::join(names, ", "));
}

}  // namespace entropic
