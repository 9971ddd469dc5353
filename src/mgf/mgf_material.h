// MGF materials and how they map to entropic's (pbrt-v4) materials and area lights.
#pragma once

#include <optional>
#include <string>

#include "core/param_dict.h"
#include "mgf/mgf_color.h"

namespace entropic {

struct MgfMaterial {
  double rd = 0, td = 0, ed = 0, rs = 0, ts = 0;  // photometric coefficients (Y)
  MgfColor rd_color, td_color, ed_color, rs_color, ts_color;
  double rs_alpha = 0, ts_alpha = 0;  // RMS facet slopes
  double nr = 1, ni = 0;              // complex index of refraction
  int sides = 2;
  bool operator==(const MgfMaterial&) const = default;
};

// The entropic material for an MGF material (the type and its parameters):
//   ts > 0          -> "dielectric" eta = nr, roughness = alpha_t (transmission tint and
//                      magnitude are not representable; a warning says so)
//   rs > 0, metal or no rd -> "conductor" reflectance = rs colour, roughness = alpha_r
//   rs > 0 and rd > 0      -> "coateddiffuse" reflectance = rd colour / (1 - rs)
//                             (mgf2rad's plastic mapping), roughness = alpha_r
//   otherwise        -> "diffuse" reflectance = rd colour (+ td, see below)
// Roughness is the RMS slope used directly as the microfacet alpha (remaproughness false).
// td (diffuse transmission) has no entropic counterpart: a diffuse material reflects it instead
// (MappedMaterial::approximated, which the reader warns about).
struct MappedMaterial {
  std::string type;
  ParamDict params;
  bool approximated = false;  // the mapping dropped something (td, transmission colour)
};
MappedMaterial map_mgf_material(const MgfMaterial& m, const FileLoc& loc);

// MGF's `ed` is a luminous exitance (lm/m^2); entropic renders radiometric units (W/m^2/sr).
// White light of 1 W is taken to give 183.07 lm, RenderPark's white luminous efficacy (its
// WHITE_EFFICACY, for equal-energy white); Radiance's mgf2rad uses 179 lm/W (WHTEFFICACY), so
// the same file is 2.3% brighter there.
inline constexpr double kMgfLuminousEfficacy = 183.07;  // lm/W

// The "diffuse" area light of an emitter (ed > 0): L = ed / (pi * kMgfLuminousEfficacy) (a
// Lambertian emitter of luminous exitance ed) as linear sRGB; two-sided when `sides 2`.
// Nullopt when ed = 0.
std::optional<ParamDict> map_mgf_emission(const MgfMaterial& m, const FileLoc& loc);

}  // namespace entropic
