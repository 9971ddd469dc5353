// "cs", "cs-sqrt" (aliases "CS", "CS1/2"): the chi-square divergence
// (eq. 6.8) of the luminance distribution from uniform, as the criteria of eq. 6.15 and
// Def. 80 (criteria/divergence_criterion.h).
#include "criteria/divergence.h"
#include "criteria/divergence_criterion.h"

namespace entropic {

namespace {
const DivergenceRegistrar kRegistrar("cs", "CS", "chi-square", chi_square_divergence_uniform,
                                     kLuminanceMoments);
}  // namespace

}  // namespace entropic
