// "kl", "kl-sqrt" (aliases "KL", "KL1/2"): the Kullback-Leibler divergence
// (eq. 6.7) of the luminance distribution from uniform, as the criteria of eq. 6.15 and
// Def. 80 (criteria/divergence_criterion.h).
#include "criteria/divergence.h"
#include "criteria/divergence_criterion.h"

namespace entropic {

namespace {
const DivergenceRegistrar kRegistrar("kl", "KL", "Kullback-Leibler", kl_divergence_uniform,
                                     kLuminanceStats);
}  // namespace

}  // namespace entropic
