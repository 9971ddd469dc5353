#include "criteria/value_stats.h"

#include <algorithm>
#include <cmath>

namespace entropic {

void ValueStats::add(double x) {
  add_moments(x);
  if (x > 0) sum_x_log2_x += x * std::log2(x);
  sum_sqrt += std::sqrt(x);
}

void ValueStats::add_moments(double x) {
  ++count;
  sum += x;
  sum_squares += x * x;
  min = std::min(min, float(x));
  max = std::max(max, float(x));
}

void ValueStats::merge(const ValueStats& other) {
  count += other.count;
  sum += other.sum;
  sum_squares += other.sum_squares;
  sum_x_log2_x += other.sum_x_log2_x;
  sum_sqrt += other.sum_sqrt;
  min = std::min(min, other.min);
  max = std::max(max, other.max);
}

double ValueStats::variance() const {
  if (count < 2) return 0;
  // Rounding can leave a tiny negative value when every sample is equal.
  return std::max(0.0, (sum_squares - sum * sum / count) / (count - 1));
}

ValueStats ValueStats::of(std::span<const double> values) {
  ValueStats s;
  for (double v : values) s.add(v);
  return s;
}

}  // namespace entropic
