// What the samplers built on the Sobol' (0,2)-sequence alone share (paddedsobol, zsobol):
// pbrt-v4's randomisations of its two dimensions, and their names.
#pragma once

#include <array>
#include <cstdint>

#include "samplers/binary_scrambling.h"
#include "samplers/sampler_params.h"
#include "samplers/sobol_matrices.h"

namespace entropic {

inline constexpr std::array<RandomizationName, 4> kSobol02Randomizations{{
    {"fastowen", Randomization::FastOwen},
    {"owen", Randomization::Owen},
    {"permutedigits", Randomization::PermuteDigits},
    {"none", Randomization::None},
}};

// Coordinate `dimension` (0 or 1) of point `index` of the (0,2)-sequence, randomised. The
// products go through the byte tables (eight lookups instead of one per set index bit; the
// bit-reversed ones for fast Owen, which starts from the reversed bits).
inline float sobol_02_sample(int dimension, uint64_t index, Randomization randomization,
                             uint32_t seed) {
  const size_t table = size_t(dimension) * 8 * 256;
  if (randomization == Randomization::FastOwen)
    return fixed_point_to_float(fast_owen_scramble_reversed(
        sobol_bits_tabulated(index, sobol_reversed_byte_tables() + table), seed));
  uint32_t v = sobol_bits_tabulated(index, sobol_byte_tables() + table);
  switch (randomization) {
    case Randomization::Owen:
      return fixed_point_to_float(owen_scramble(v, seed));
    case Randomization::PermuteDigits:  // in base 2 a digit permutation is a bit flip
      return fixed_point_to_float(xor_scramble(v, seed));
    default:
      return fixed_point_to_float(v);
  }
}

}  // namespace entropic
