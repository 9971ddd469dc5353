// "cs": the chi-square oracle (thesis Def. 79): weight F^ D_chi2(p, uniform), with
// D_chi2 = N_s sum_k p_k^2 - 1 (criteria/divergence.h, eq. 6.8).
#include "criteria/divergence.h"
#include "radiosity/divergence_oracle.h"

namespace entropic {
namespace {

double cs_weight(const ValueStats& F) { return F.sum * chi_square_divergence_uniform(F); }

const DistributionOracleRegistrar kRegistrar(
    "cs", "Chi-square rho_i A_i A_j F^ D_chi2(p, uniform) B_j (Def. 79)", cs_weight);

}  // namespace
}  // namespace entropic
