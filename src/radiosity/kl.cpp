// "kl": the Kullback-Leibler oracle (thesis Def. 79): weight F^ D_KL(p, uniform), the
// divergence in bits (criteria/divergence.h, eq. 6.7). By eqs. 6.10-6.13 it is the classic
// mutual-information oracle (mi, alpha = 1) times A_T N_s / ln 2, the ln 2 from bits against
// nats; the thesis' runs of the two differ all the same [A18].
#include "criteria/divergence.h"
#include "radiosity/divergence_oracle.h"

namespace entropic {
namespace {

double kl_weight(const ValueStats& F) { return F.sum * kl_divergence_uniform(F); }

const DistributionOracleRegistrar kRegistrar(
    "kl", "Kullback-Leibler rho_i A_i A_j F^ D_KL(p, uniform) B_j (Def. 79)", kl_weight);

}  // namespace
}  // namespace entropic
