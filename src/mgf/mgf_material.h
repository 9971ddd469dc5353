// MGF materials and how they map to entropic's (pbrt-v4) materials and area lights.
#pragma once

#include <optional>
#include <string>
#include <vector>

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

// The entropic (pbrt-v4) material for an MGF material. Without transmission:
//   rs > 0, metal or no rd -> "conductor" reflectance = rs colour, roughness = alpha_r
//   rs > 0 and rd > 0      -> "coateddiffuse" reflectance = rd colour / (1 - rs)
//                             (mgf2rad's plastic mapping), roughness = alpha_r
//   otherwise              -> "diffuse" reflectance = rd colour
// With ts > 0 on a one-sided surface with an index (ir nr != 1): a "dielectric" interface,
// eta = nr, roughness = alpha_t (the transmittance's colour and magnitude, which MGF gives
// for 5 mm of the medium, are not represented). Any other transmitting surface is thin (MGF's
// `sides 2`, or no index), and is split by the share p = rs + ts of specular scattering:
//   specular part S: "thindielectric" whose slab reflectance at normal incidence is rs / p
//                    (so it transmits ts / p), tinted by the rs and ts colours with their
//                    largest channel at 1 (entropic's extension; no tint for grey), so that
//                    a coloured pane transmits ts times its tint's luminance; "conductor"
//                    (rs colour) when ts = 0
//   diffuse part D:  "diffusetransmission" reflectance rd / (1 - p), transmittance
//                    td / (1 - p); "diffuse" when td = 0
// and the material is "mix" of D and S with amount p (S with probability p), whose mean is
// MGF's rd + td + rs + ts at normal incidence; S or D alone when the other has no share.
// Roughness is the RMS slope used directly as the microfacet alpha (remaproughness false).
// Reflectance colours outside the sRGB gamut are scaled down into it (out_of_gamut says so).
struct MappedMaterial {
  struct Part {  // a named material that "mix" refers to, to define before it
    std::string name;
    ParamDict params;  // with its "string type"
  };
  std::string type;
  ParamDict params;
  std::vector<Part> parts;
  std::vector<std::string> notes;  // what the mapping could not keep, for a warning
  bool out_of_gamut = false;       // a colour was scaled down into the sRGB gamut
};
// `name` makes the parts' names ("<name>-specular", "<name>-diffuse"), which must be unique
// in the scene.
MappedMaterial map_mgf_material(const MgfMaterial& m, const std::string& name, const FileLoc& loc);

// The eta of a thin dielectric slab whose reflectance at normal incidence is `slab`
// (0 <= slab < 1): one face reflects r = slab / (2 - slab), and r = ((eta-1)/(eta+1))^2.
double thin_dielectric_eta(double slab);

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
