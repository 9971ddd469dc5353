// pbrt-v4's film "whitebalance": the colour temperature of the light that should come out
// grey. entropic renders RGB in which a constant (equal-energy) spectrum is grey, so the
// balance is a von Kries adaptation, in the Bradford cone space that pbrt-v4 uses, from the
// illuminant's white to that grey.
#pragma once

#include <array>

#include "core/math.h"
#include "core/rgb.h"

namespace entropic {

// A linear map of RGB colours, row-major.
struct ColorMatrix {
  std::array<float, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};
  RGB operator()(const RGB& c) const {
    return RGB(m[0] * c.r + m[1] * c.g + m[2] * c.b, m[3] * c.r + m[4] * c.g + m[5] * c.b,
               m[6] * c.r + m[7] * c.g + m[8] * c.b);
  }
  bool is_identity() const { return m == ColorMatrix{}.m; }
};

// CIE daylight locus (CIE 15): the chromaticity of illuminant D at correlated colour
// temperature `kelvin`, 4000-25000 K.
Point2 daylight_chromaticity(double kelvin);

// The white balance for light of temperature `kelvin` (> 0), as pbrt-v4 chooses it: CIE
// illuminant D at kelvin * 1.4388 / 1.4380 (the nominal temperatures of D65 and D50 on the
// revised radiation constant) from 4000 K on, a blackbody below. The illuminant's colour maps
// to grey of the same luminance.
ColorMatrix white_balance(double kelvin);

}  // namespace entropic
