// One kept sample of a pixel's entropy quadtree (the adaptive sampler's tree scheme,
// integrators/adaptive_render.cpp). With a budget every pixel's tree keeps all of its samples
// until the last split of the image, so the record is 8 bytes: the linear radiance as three
// halves (Imath's, 11 significant bits: about 5e-4 of each component), the sign of its
// film-filter weight in r's sign bit (a valid radiance has none of its own; an invalid one is
// kept as NaN) and the sample's cell in the pixel's grid of 2^maxdepth x 2^maxdepth
// (maxdepth <= 8). The tree weighs a sample by that sign only (adaptive_render.cpp says why).
#pragma once

#include <Imath/half.h>

#include <cmath>
#include <cstdint>

#include "core/rgb.h"

namespace entropic {

struct TreeSample {
  Imath::half r, g, b;
  uint8_t cell_x, cell_y;

  // Components above half's largest finite value (65504) are kept as it; a colour with a NaN,
  // infinite or negative component is kept as NaN, for the summaries to reject the sample as
  // they would have.
  static TreeSample of(RGB color, int cell_x, int cell_y, float weight);
  RGB color() const { return RGB(std::abs(float(r)), float(g), float(b)); }
  float weight() const { return r.isNegative() ? -1.0f : 1.0f; }
};

}  // namespace entropic
