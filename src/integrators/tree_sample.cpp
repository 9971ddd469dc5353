#include "integrators/tree_sample.h"

#include <cmath>
#include <limits>

namespace entropic {

namespace {

Imath::half to_half(float v) {
  // A finite value beyond half's range would become infinite, and the sample invalid.
  const float largest = float(std::numeric_limits<Imath::half>::max());
  return Imath::half(std::isfinite(v) ? std::min(v, largest) : v);
}

}  // namespace

TreeSample TreeSample::of(RGB color, int cell_x, int cell_y) {
  return {to_half(color.r), to_half(color.g), to_half(color.b), uint8_t(cell_x),
          uint8_t(cell_y)};
}

}  // namespace entropic
