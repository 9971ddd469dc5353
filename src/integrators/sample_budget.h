// How a budget of samples is shared out before it is spent: in proportion to weights with
// per-item caps (the supersample scheme's pixels, the display preset's tiles), and the
// samples per pixel that serving the highest spread / n^power first converges to (the batch
// scheme's tile budgets, integrators/adaptive_render.cpp).
#pragma once

#include <vector>

namespace entropic {

// Shares `extra` samples in proportion to the weights, at most caps[i] to item i (the excess
// of capped items goes to the others), rounded by largest remainder so that they sum to
// `extra` (or to the sum of the caps if that is less). Ties go to the lower index.
std::vector<int> proportional_shares(const std::vector<double>& weights, long long extra,
                                     const std::vector<int>& caps);

// The counts n_i = clamp((spread_i / lambda)^(1/power), have_i, max_spp) whose sum is
// `total`: where giving the next samples to the highest value_i = spread_i / n_i^power ends,
// from pixels that have have_i samples (every pixel that gets more ends at value = lambda).
// With power 0 the value does not fall with n: n_i is max_spp where spread_i > lambda, else
// have_i, and the sum is the largest such sum not above `total`. If no lambda reaches the
// total (too few pixels with a spread), the pixels with a spread get max_spp and the sum
// falls short.
std::vector<double> equal_priority_counts(const std::vector<float>& spread,
                                          const std::vector<int>& have, int max_spp,
                                          long long total, float power);

}  // namespace entropic
