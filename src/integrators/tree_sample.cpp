#include "integrators/tree_sample.h"

#include <bit>
#include <cmath>
#include <limits>

#include "integrators/ray_integrator.h"

namespace entropic {

namespace {

// v in [0, 65504] (a valid radiance component, clamped to half's largest finite value) to
// half, rounded to nearest even as Imath's conversion: Imath's handles every float in ~30
// branchy instructions per component, which was 1% of the tree's render. A normal half keeps
// the float's top 10 mantissa bits with its exponent rebased from 127 to 15; adding 0xfff
// plus the lowest kept bit before the shift rounds the 13 dropped bits to even, a carry
// moving into the exponent as it should. Below 2^-14 the half is subnormal: v * 2^24 (exact,
// below 1024) rounded to an integer, to even, by adding and taking away 2^23.
Imath::half to_half(float v) {
  Imath::half h;
  const uint32_t f = std::bit_cast<uint32_t>(v);
  if (f < 0x38800000u) {  // below 2^-14
    h.setBits(uint16_t((v * 16777216.0f + 8388608.0f) - 8388608.0f));
  } else {
    const uint32_t rebased = f - (112u << 23);
    h.setBits(uint16_t((rebased + 0xfffu + ((rebased >> 13) & 1u)) >> 13));
  }
  return h;
}

// +0 for -0, so that the sign bit is the weight's alone; a finite value beyond half's range
// would become infinite, and the sample invalid.
float representable(float v) {
  return std::min(std::abs(v), float(std::numeric_limits<Imath::half>::max()));
}

}  // namespace

TreeSample TreeSample::of(RGB color, int cell_x, int cell_y, float weight) {
  TreeSample s;
  if (is_valid_radiance(color)) {
    s.r = to_half(representable(color.r));
    s.g = to_half(representable(color.g));
    s.b = to_half(representable(color.b));
  } else {
    s.r = s.g = s.b = std::numeric_limits<Imath::half>::quiet_NaN();
  }
  s.cell_x = uint8_t(cell_x);
  s.cell_y = uint8_t(cell_y);
  if (weight < 0) s.r.setBits(s.r.bits() | 0x8000);
  return s;
}

}  // namespace entropic
