#include "radiosity/oracle.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace entropic {

OracleRegistry& oracle_registry() {
  static OracleRegistry registry("oracle");
  return registry;
}

ParamSpec lines_param(int default_lines) {
  return {"lines", "integer", std::to_string(default_lines),
          "random lines (point pairs) per link for the form-factor samples"};
}

int read_lines(const ParamDict& params, int default_lines) {
  int lines = params.get_int("lines", default_lines);
  if (lines < 1) throw_error(params.find("lines")->loc, "'lines' must be at least 1");
  return lines;
}

ParamSpec alpha_param() {
  return {"alpha", "float", "1", "entropic index of h_alpha, > 0; 1 is the Shannon limit"};
}

double read_alpha(const ParamDict& params) {
  float alpha = params.get_float("alpha", 1.0f);
  if (!(alpha > 0 && std::isfinite(alpha)))
    throw_error(params.find("alpha")->loc, "'alpha' must be positive and finite, got {}", alpha);
  return alpha;
}

ValueStats sample_stats(std::span<const float> F) {
  ValueStats stats;
  for (float f : F) stats.add(f);
  return stats;
}

double largest_deviation(const ValueStats& values) {
  if (values.count == 0) return 0;
  double mean = values.mean();
  return std::max(values.max - mean, mean - values.min);
}

}  // namespace entropic
