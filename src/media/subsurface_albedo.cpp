#include "media/subsurface_albedo.h"

#include <cmath>

namespace entropic {

double diffuse_fresnel_reflectance(double eta) {
  return -1.440 / (eta * eta) + 0.710 / eta + 0.668 + 0.0636 * eta;
}

double dipole_diffuse_reflectance(double reduced_albedo, double eta) {
  double fdr = diffuse_fresnel_reflectance(eta);
  double A = (1 + fdr) / (1 - fdr);
  double root = std::sqrt(3 * (1 - reduced_albedo));
  return reduced_albedo / 2 * (1 + std::exp(-4.0 / 3.0 * A * root)) * std::exp(-root);
}

double invert_dipole_reflectance(double reflectance, double eta) {
  if (!(reflectance > 0)) return 0;
  if (reflectance >= 1) return 1;
  double lo = 0, hi = 1;  // Rd rises monotonically over [0, 1]
  for (int i = 0; i < 60; ++i) {
    double mid = (lo + hi) / 2;
    (dipole_diffuse_reflectance(mid, eta) < reflectance ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

Coefficients coefficients_from_reflectance(const RGB& reflectance, const RGB& mfp, float eta,
                                           float g) {
  Coefficients c{RGB(0), RGB(0), g};
  for (int i = 0; i < 3; ++i) {
    double reduced = invert_dipole_reflectance(reflectance[i], eta);
    double albedo = reduced / (1 - g + g * reduced);
    c.sigma_s[i] = float(albedo / mfp[i]);
    c.sigma_a[i] = float((1 - albedo) / mfp[i]);
  }
  return c;
}

}  // namespace entropic
