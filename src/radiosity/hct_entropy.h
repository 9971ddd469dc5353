// The Havrda-Charvat-Tsallis (HCT) entropy term of the generalised-entropy oracles (thesis
// eq. 5.1 with k = 1, Def. 71): h_alpha(p) = (p - p^alpha) / (alpha - 1), whose alpha -> 1
// limit is the Shannon term -p ln p (in nats, eq. 5.2). TI applies it to a form factor, IS to
// three of them, and MI(alpha) is the Jensen gap of its concavity.
#pragma once

namespace entropic {

// Whether alpha is close enough to 1 for the Shannon limit: the general forms divide by
// alpha - 1, so within 1e-6 of 1 the analytic limit is used instead.
bool is_shannon_limit(double alpha);

// h_alpha(p) for p >= 0 and a fixed alpha > 0; 0 at p = 0 (0 ln 0 = 0, eq. 2.72) and at p = 1.
// It is concave, positive on (0, 1) and negative above 1. The evaluation is chosen once per
// alpha because the oracles call it for every form-factor sample: a quarter-integer alpha
// away from 1 (0.5, 0.75, 1.25, 1.5, ..., the thesis' values) takes p^alpha from square
// roots, five to nine times cheaper than the logarithm and expm1 of the general form.
class HctTerm {
 public:
  explicit HctTerm(double alpha);
  double operator()(double p) const;

 private:
  enum class Form { kShannon, kQuarterPower, kGeneral };
  double alpha_;
  Form form_;
  int quarters_ = 0;  // 4 alpha, for kQuarterPower
};

}  // namespace entropic
