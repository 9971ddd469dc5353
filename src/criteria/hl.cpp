// "hl", "hl-sqrt" (aliases "HL", "HL1/2"): the Hellinger divergence (eq. 6.9, not squared
// [A12]) of the luminance distribution from uniform, as the criteria of eq. 6.15 and Def. 80
// (criteria/divergence_criterion.h).
#include "criteria/divergence.h"
#include "criteria/divergence_criterion.h"

namespace entropic {

namespace {
const DivergenceRegistrar kRegistrar("hl", "HL", "Hellinger", hellinger_divergence_uniform,
                                     kLuminanceStats);
}  // namespace

}  // namespace entropic
