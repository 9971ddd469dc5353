// Refinement oracles of hierarchical radiosity (thesis §2.4.4, ch. 5, §6.3). An oracle looks
// at a candidate link from source element j to receiver element i and returns its kernel
// tau_ij; the solvers accept the link at the current level when
//     rho_i tau_ij B_j < epsilon                                   (eq. 5.11)
// and refine otherwise. Scene constants of the thesis' forms (1/A_T, 1/N_s, ...) stay in the
// kernels where the thesis writes them, so epsilon carries only the user's threshold.
// RGB to scalar (ambiguity A24 of the digest): the solvers pass rho_i and B_j as luminances.
#pragma once

#include <memory>
#include <span>

#include "core/registry.h"
#include "criteria/value_stats.h"

namespace entropic {

// What an oracle sees of a candidate link.
struct OracleInput {
  double receiver_area = 0;  // A_i
  double source_area = 0;    // A_j
  double total_area = 0;     // A_T, all patches
  // F_k for the link's lines: point-to-point kernels with visibility, x_k on i, y_k on j.
  std::span<const float> F;
  // Point-to-patch factors F_{x_m -> j} (oracles with points() > 0 only).
  std::span<const float> point_factors;
};

class Oracle {
 public:
  explicit Oracle(int lines, int points = 0) : lines_(lines), points_(points) {}
  virtual ~Oracle() = default;
  virtual double kernel(const OracleInput& in) const = 0;
  // Lines per link: area-to-area pairs, or lines per point when points() > 0.
  int lines() const { return lines_; }
  // Receiver points with a point-to-patch factor each (the received-radiosity oracle).
  int points() const { return points_; }

 private:
  int lines_, points_;
};

struct OracleContext {};

using OracleRegistry = Registry<std::shared_ptr<const Oracle>, OracleContext>;
OracleRegistry& oracle_registry();

// The "integer lines" parameter every oracle declares, with its own default; validated >= 1.
ParamSpec lines_param(int default_lines);
int read_lines(const ParamDict& params, int default_lines);

// The "float alpha" parameter of the generalised-entropy oracles (ti, is, mi), default 1
// (their Shannon forms); validated positive and finite, the range where h_alpha is concave.
ParamSpec alpha_param();
double read_alpha(const ParamDict& params);

// The F_k (or the point factors) as one-pass statistics: count, sum, min, max and the sums
// of squares, x log2 x and square roots that the kernels read.
ValueStats sample_stats(std::span<const float> F);
// max{max - mean, mean - min}: how far the extreme values stray from the mean (the kernel of
// KS, eq. 2.68, and RS, eq. 2.69); 0 for no values.
double largest_deviation(const ValueStats& values);

}  // namespace entropic
