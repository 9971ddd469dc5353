// The oracles of thesis §6.3 on the distribution of a link's samples: with
// F^ = sum_k F_k and p_k = F_k / F^ (eq. 6.10), refine while
//     rho_i A_i A_j weight(F_k) B_j >= epsilon,
// where weight is F^ D(p, uniform) for the f-divergences (Def. 79: kl, cs, hl) and F^2 V for
// the variance (vt). F^ is the sum of the F_k, as the derivation of eqs. 6.10-6.13 needs
// [A13]; the mean would only divide the kernels by N_s. All-zero samples leave p undefined,
// and their weight is 0 (F^ = 0).
#pragma once

#include "criteria/value_stats.h"

namespace entropic {

// weight(F_k) from the statistics of the F_k.
using SampleWeight = double (*)(const ValueStats& F);

// Registers oracle `name` with the kernel A_i A_j weight(F_k) and 10 lines by default.
struct DistributionOracleRegistrar {
  DistributionOracleRegistrar(const char* name, const char* summary, SampleWeight weight);
};

}  // namespace entropic
