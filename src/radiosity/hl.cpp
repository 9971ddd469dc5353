// "hl": the Hellinger oracle (thesis Def. 79): weight F^ D_h2(p, uniform), with
// D_h2 = (1/2) sum_k (sqrt p_k - N_s^-1/2)^2 (criteria/divergence.h, eq. 6.9), the divergence
// itself rather than its square as Def. 79 is printed [A12].
#include "criteria/divergence.h"
#include "radiosity/divergence_oracle.h"

namespace entropic {
namespace {

double hl_weight(const ValueStats& F) { return F.sum * hellinger_divergence_uniform(F); }

const DistributionOracleRegistrar kRegistrar(
    "hl", "Hellinger rho_i A_i A_j F^ D_h2(p, uniform) B_j (Def. 79)", hl_weight);

}  // namespace
}  // namespace entropic
