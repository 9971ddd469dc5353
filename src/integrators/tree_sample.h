// One kept sample of a pixel's entropy quadtree (the adaptive sampler's tree scheme,
// integrators/adaptive_render.cpp). With a budget every pixel's tree keeps all of its samples
// until the last split of the image, so the record is 8 bytes: the linear radiance as three
// halves (Imath's, 11 significant bits: about 5e-4 of each component) and the sample's cell in
// the pixel's grid of 2^maxdepth x 2^maxdepth (maxdepth <= 8). Its film-filter weight is not
// kept: the tree recomputes it at the end from the sample's index (adaptive_render.cpp).
#pragma once

#include <Imath/half.h>

#include <cstdint>

#include "core/rgb.h"

namespace entropic {

struct TreeSample {
  Imath::half r, g, b;
  uint8_t cell_x, cell_y;

  // Components above half's largest finite value (65504) are kept as it; NaN, infinite and
  // negative components stay so, for the summaries to reject the sample as they would have.
  static TreeSample of(RGB color, int cell_x, int cell_y);
  RGB color() const { return RGB(float(r), float(g), float(b)); }
};

}  // namespace entropic
