// The parameters pbrt-v4's media share: the coefficients sigma_a and sigma_s with their
// "scale", the phase function's "g", and emission "Le" with "Lescale".
#pragma once

#include <vector>

#include "core/param_dict.h"
#include "core/rgb.h"

namespace entropic {

// sigma_a, sigma_s, scale, g.
std::vector<ParamSpec> coefficient_params();
// Le, Lescale (one value: pbrt-v4's homogeneous and cloud media).
std::vector<ParamSpec> emission_params();

struct Coefficients {
  RGB sigma_a, sigma_s;  // scale applied
  float g;
};
Coefficients read_coefficients(const ParamDict& params);
float read_g(const ParamDict& params);  // "g", checked to lie in (-1, 1)

// "Le" without "Lescale": black if absent; spectra and blackbodies at unit luminance, RGB as
// given (pbrt-v4's normalisation of emission, lights/emission.h).
RGB read_medium_Le(const ParamDict& params);

// pbrt-v4's emission of a temperature grid: a blackbody (peak 1) at (t - offset) * scale
// kelvin, nothing at or below 100 K.
RGB temperature_emission(float t, float offset, float scale);

// Appends `extra` to `specs`.
std::vector<ParamSpec> concat(std::vector<ParamSpec> specs, const std::vector<ParamSpec>& extra);

}  // namespace entropic
