#include "radiosity/hct_entropy.h"

#include <cmath>

namespace entropic {
namespace {

// Up to alpha = 4: p^(m/4) as the m-th power of the fourth root loses about m ulps.
constexpr int kMaxQuarters = 16;

// Near alpha = 1 the quarter-power form p - p^alpha cancels; from a quarter away the
// division by alpha - 1 amplifies its rounding at most fourfold.
bool is_quarter_power(double alpha, int* quarters) {
  double m = std::round(4 * alpha);
  if (std::abs(4 * alpha - m) > 1e-12 || m < 1 || m > kMaxQuarters || m == 4) return false;
  *quarters = int(m);
  return true;
}

double quarter_power(double p, int quarters) {
  double half = std::sqrt(p);
  double result = quarters % 2 ? std::sqrt(half) : 1;  // p^(1/4) for odd quarters
  for (int m = quarters / 2; m > 0; --m) result *= half;
  return result;
}

}  // namespace

bool is_shannon_limit(double alpha) { return std::abs(alpha - 1) < 1e-6; }

HctTerm::HctTerm(double alpha) : alpha_(alpha) {
  if (is_shannon_limit(alpha))
    form_ = Form::kShannon;
  else if (is_quarter_power(alpha, &quarters_))
    form_ = Form::kQuarterPower;
  else
    form_ = Form::kGeneral;
}

double HctTerm::operator()(double p) const {
  if (!(p > 0)) return 0;
  switch (form_) {
    case Form::kShannon:
      return -p * std::log(p);
    case Form::kQuarterPower:
      return (p - quarter_power(p, quarters_)) / (alpha_ - 1);
    case Form::kGeneral:
      break;
  }
  // p - p^alpha = -p (p^(alpha-1) - 1) = -p expm1((alpha - 1) ln p): no cancellation as
  // alpha nears 1, so the general form meets the limit smoothly.
  return -p * std::expm1((alpha_ - 1) * std::log(p)) / (alpha_ - 1);
}

}  // namespace entropic
