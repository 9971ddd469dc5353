#include "integrators/tree_sample.h"

#include <cmath>
#include <limits>

#include "integrators/ray_integrator.h"

namespace entropic {

namespace {

// v >= 0 (or -0, kept as +0, so that the sign bit is the weight's alone). A finite value beyond
// half's range would become infinite, and the sample invalid.
Imath::half to_half(float v) {
  return Imath::half(std::min(std::abs(v), float(std::numeric_limits<Imath::half>::max())));
}

}  // namespace

TreeSample TreeSample::of(RGB color, int cell_x, int cell_y, float weight) {
  const Imath::half nan = std::numeric_limits<Imath::half>::quiet_NaN();
  const bool valid = is_valid_radiance(color);
  TreeSample s{valid ? to_half(color.r) : nan, valid ? to_half(color.g) : nan,
               valid ? to_half(color.b) : nan, uint8_t(cell_x), uint8_t(cell_y)};
  if (weight < 0) s.r.setBits(s.r.bits() | 0x8000);
  return s;
}

}  // namespace entropic
