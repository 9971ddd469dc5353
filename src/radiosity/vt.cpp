// "vt": the variance oracle (thesis §6.3.2): weight F^2 V(p, q), with
// V = mean(p_k^2) - 1/N_s^2 the variance of p about its mean 1/N_s (x^2 in place of x log x in
// Jensen's inequality). F^2 V is the biased sample variance of the F_k, and V = D_chi2 / N_s^2,
// so vt is cs times F^ / N_s^2: biased towards strongly coupled pairs.
#include <algorithm>

#include "radiosity/divergence_oracle.h"

namespace entropic {
namespace {

double vt_weight(const ValueStats& F) {
  if (!(F.sum > 0)) return 0;
  double n = F.count;
  double mean_p2 = F.sum_squares / (F.sum * F.sum) / n;
  // Rounding can leave V a hair below 0 for equal samples.
  return F.sum * F.sum * std::max(0.0, mean_p2 - 1 / (n * n));
}

const DistributionOracleRegistrar kRegistrar(
    "vt", "Variance rho_i A_i A_j F^2 V(p, q) B_j (section 6.3.2)", vt_weight);

}  // namespace
}  // namespace entropic
