// The f-divergence criteria of thesis section 6.4 on the luminance Y of the samples (eq. 2.53):
// with p_i = Y_i / sum_j Y_j (eq. 6.14) against the uniform q_i = 1/n, refine while
//   (1/n) mean(Y) D(p, q) >= epsilon          (eq. 6.15: "kl", "cs", "hl")
//   (1/n) mean(Y) sqrt(D(p, q)) >= epsilon    (Def. 80: "kl-sqrt", "cs-sqrt", "hl-sqrt").
// mean(Y) (eq. 6.16) weights the divergence as Glassner's mean weights the classic contrast;
// n is the current sample count of the node [A11], which guarantees that batches end.
// All-zero samples leave p undefined; mean(Y) = 0, so they stop.
#pragma once

#include "criteria/node_summary.h"
#include "criteria/value_stats.h"

namespace entropic {

using UniformDivergence = double (*)(const ValueStats&);

// Registers the plain and square-root criteria of one divergence, as `name` and
// `name`-sqrt, with the thesis' names `thesis_name` and `thesis_name`1/2 as aliases.
// `reads`: the luminance statistics the divergence needs (kLuminanceStats or, for one that
// reads only the moments, kLuminanceMoments).
struct DivergenceRegistrar {
  DivergenceRegistrar(const char* name, const char* thesis_name, const char* title,
                      UniformDivergence divergence, Quantities reads);
};

}  // namespace entropic
