#include "media/medium_params.h"

#include "core/color.h"
#include "lights/emission.h"

namespace entropic {

std::vector<ParamSpec> coefficient_params() {
  return {{"sigma_a", "spectrum", "1 1 1", "absorption coefficient (per unit distance)"},
          {"sigma_s", "spectrum", "1 1 1", "scattering coefficient (per unit distance)"},
          {"scale", "float", "1", "multiplies sigma_a and sigma_s"},
          {"g", "float", "0", "Henyey-Greenstein asymmetry in (-1, 1)"}};
}

std::vector<ParamSpec> emission_params() {
  return {{"Le", "spectrum", "0 0 0", "emitted radiance (emission adds sigma_a Le per unit length)"},
          {"Lescale", "float", "1", "multiplies Le"}};
}

Coefficients read_coefficients(const ParamDict& params) {
  float scale = params.get_float("scale", 1);
  return {params.get_rgb("sigma_a", RGB(1)) * scale, params.get_rgb("sigma_s", RGB(1)) * scale,
          read_g(params)};
}

float read_g(const ParamDict& params) {
  float g = params.get_float("g", 0);
  if (!(g > -1 && g < 1)) throw_error(params.find("g")->loc, "'g' must lie in (-1, 1)");
  return g;
}

RGB read_medium_Le(const ParamDict& params) { return read_emission(params, "Le", RGB(0)); }

RGB temperature_emission(float t, float offset, float scale) {
  float kelvin = (t - offset) * scale;
  return kelvin > 100 ? blackbody_rgb(kelvin) : RGB(0);
}

std::vector<ParamSpec> concat(std::vector<ParamSpec> specs, const std::vector<ParamSpec>& extra) {
  specs.insert(specs.end(), extra.begin(), extra.end());
  return specs;
}

}  // namespace entropic
