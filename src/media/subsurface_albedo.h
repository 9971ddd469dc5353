// The "subsurface" material's albedo inversion: pbrt-v4 lets a scene give a subsurface
// material's look as a diffuse reflectance and a mean free path instead of coefficients. entropic
// turns them into sigma_a and sigma_s by inverting the diffuse reflectance of the classical
// dipole (H. W. Jensen, S. R. Marschner, M. Levoy, P. Hanrahan, "A Practical Model for
// Subsurface Light Transport", SIGGRAPH 2001): a semi-infinite homogeneous medium under a flat
// dielectric boundary. pbrt-v4 inverts the tables of its own photon beam diffusion BSSRDF
// instead, so the two give somewhat different coefficients for the same reflectance.
#pragma once

#include "core/rgb.h"
#include "media/medium_params.h"

namespace entropic {

// The Fresnel reflectance of a dielectric boundary averaged over the cosine-weighted
// hemisphere of inside directions (eta: inside over outside), as Jensen et al. 2001 give it
// (Egan and Hilgeman's fit): Fdr = -1.440 / eta^2 + 0.710 / eta + 0.668 + 0.0636 eta.
double diffuse_fresnel_reflectance(double eta);

// The total diffuse reflectance of the dipole: Jensen et al. 2001's Rd(r) integrated over the
// plane (as Jensen and Buhler 2002 write it),
//   Rd(a') = a'/2 (1 + exp(-4/3 A sqrt(3 (1 - a')))) exp(-sqrt(3 (1 - a'))),
// with A = (1 + Fdr) / (1 - Fdr) and a' = sigma_s' / sigma_t' the reduced albedo; it rises
// from 0 at a' = 0 to 1 at a' = 1.
double dipole_diffuse_reflectance(double reduced_albedo, double eta);

// The reduced albedo a' in [0, 1] whose Rd is `reflectance` (clamped to [0, 1]), by bisection.
double invert_dipole_reflectance(double reflectance, double eta);

// The coefficients of the medium with diffuse reflectance `reflectance` and mean free path
// `mfp` = 1 / sigma_t per channel under a boundary of index `eta`, with Henyey-Greenstein
// asymmetry g: the reduced albedo a' from the inversion gives the single-scattering albedo
// a = a' / (1 - g + g a') (as sigma_s' = (1 - g) sigma_s), then sigma_s = a / mfp and
// sigma_a = (1 - a) / mfp.
Coefficients coefficients_from_reflectance(const RGB& reflectance, const RGB& mfp, float eta,
                                           float g);

}  // namespace entropic
