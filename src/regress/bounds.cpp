#include "regress/bounds.h"

#include <fmt/format.h>

#include <cmath>

namespace entropic {

std::vector<BoundCheck> check_bounds(const Bounds& b, const ImageMetrics& m) {
  std::vector<BoundCheck> checks;
  auto add = [&](const char* metric, const char* key, bool at_least,
                 const std::optional<double>& limit, double value) {
    if (!limit) return;
    const bool passed = at_least ? value >= *limit : value <= *limit;  // false for NaN
    checks.push_back({metric, key, at_least, *limit, value, passed});
  };
  add("PSNRp", "psnr_p_min", true, b.psnr_p_min, m.psnr_p);
  add("RMSEp", "rmse_p_max", false, b.rmse_p_max, m.rmse_p);
  add("relMSE", "mse_relative_max", false, b.mse_relative_max, m.mse_relative);
  add("|bias|", "mean_bias_max", false, b.mean_bias_max, std::abs(m.mean_bias));
  return checks;
}

std::string format_check(const BoundCheck& c) {
  const char* relation = c.at_least ? (c.passed ? ">=" : "<") : (c.passed ? "<=" : ">");
  // Relative errors and biases are small numbers: significant digits, not decimals.
  if (c.key == "mse_relative_max" || c.key == "mean_bias_max")
    return fmt::format("{} {:.4g} {} {:.4g}", c.metric, c.value, relation, c.limit);
  // Two decimals, more when they would show a value just off its bound as equal to it.
  int decimals = 2;
  while (decimals < 6 && c.value != c.limit &&
         fmt::format("{:.{}f}", c.value, decimals) == fmt::format("{:.{}f}", c.limit, decimals))
    ++decimals;
  return fmt::format("{} {:.{}f} {} {:.{}f}", c.metric, c.value, decimals, relation, c.limit,
                     decimals);
}

}  // namespace entropic
