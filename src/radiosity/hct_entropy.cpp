#include "radiosity/hct_entropy.h"

#include <cmath>

namespace entropic {

bool is_shannon_limit(double alpha) { return std::abs(alpha - 1) < 1e-6; }

double hct_term(double p, double alpha) {
  if (!(p > 0)) return 0;
  double log_p = std::log(p);
  if (is_shannon_limit(alpha)) return -p * log_p;
  // p - p^alpha = -p (p^(alpha-1) - 1) = -p expm1((alpha - 1) ln p): no cancellation as
  // alpha nears 1, so the general form meets the limit smoothly.
  return -p * std::expm1((alpha - 1) * log_p) / (alpha - 1);
}

}  // namespace entropic
