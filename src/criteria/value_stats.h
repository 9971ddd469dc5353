// One-pass statistics of a set of nonnegative values (one colour channel, the luminance or
// the geometry factor of a node's samples). They hold exactly what the refinement criteria of
// the thesis need, without storing the values:
//   - min and max, for the classic (eq. 2.6) and binary (eqs. 4.12, 4.16) contrasts;
//   - sum and sum of x log2 x, for the entropy of p_i = x_i / sum_j x_j (eqs. 4.3, 4.9);
//   - sum of squares, for the sample variance (eq. B.2) and chi-square (eq. 6.8);
//   - sum of square roots, for the Hellinger divergence (eq. 6.9).
// Statistics merge, so a scheme can combine the summaries of sample subsets (quadrants).
#pragma once

#include <span>

#include "core/math.h"

namespace entropic {

struct ValueStats {
  int count = 0;
  double sum = 0;
  double sum_squares = 0;
  double sum_x_log2_x = 0;  // with 0 log 0 = 0 (eq. 2.72)
  double sum_sqrt = 0;
  float min = kInfinity;
  float max = 0;

  // `x` must be finite and >= 0 (NodeSummary rejects other samples before they get here).
  void add(double x);
  // Only count, sum, sum_squares, min and max (NodeSummary's kLuminanceMoments).
  void add_moments(double x);
  void merge(const ValueStats& other);

  double mean() const { return count > 0 ? sum / count : 0.0; }
  // The unbiased sample variance (n - 1 in the denominator, eq. B.2); 0 for n < 2.
  double variance() const;

  static ValueStats of(std::span<const double> values);
};

}  // namespace entropic
