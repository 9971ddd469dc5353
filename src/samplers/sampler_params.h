// Parameters shared by the samplers: sample count, seed and randomisation strategy.
#pragma once

#include <span>
#include <string>

#include "core/param_dict.h"

namespace entropic {

// Reads "integer pixelsamples" (default 16) and checks that it is at least 1.
int read_pixel_samples(const ParamDict& params);
// The same for samplers whose pixels are stratified best at powers of two, with a warning
// (naming `sampler`) for other counts.
int read_power_of_two_pixel_samples(const ParamDict& params, const std::string& sampler);

enum class Randomization { None, PermuteDigits, FastOwen, Owen, Xor };

struct RandomizationName {
  const char* name;
  Randomization value;
};

// Reads "string randomization": one of `valid`, whose first entry is the default; anything
// else is an error at the parameter that lists the valid names.
Randomization read_randomization(const ParamDict& params, const std::string& sampler,
                                 std::span<const RandomizationName> valid);

}  // namespace entropic
