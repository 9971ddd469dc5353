#include "integrators/sample_budget.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace entropic {

std::vector<int> proportional_shares(const std::vector<double>& weights, long long extra,
                                     const std::vector<int>& caps) {
  const size_t n = weights.size();
  std::vector<double> share(n, 0);
  std::vector<bool> capped(n, false);
  long long left = extra;
  for (;;) {
    double sum = 0;
    size_t open = 0;
    for (size_t i = 0; i < n; ++i)
      if (!capped[i]) sum += weights[i], ++open;
    if (open == 0) break;
    bool any_capped = false;
    for (size_t i = 0; i < n; ++i) {
      if (capped[i]) continue;
      share[i] = double(left) * (sum > 0 ? weights[i] / sum : 1.0 / double(open));
      if (share[i] > caps[i]) {
        share[i] = caps[i], capped[i] = true, any_capped = true;
        left -= caps[i];
      }
    }
    if (!any_capped) break;
  }
  std::vector<int> counts(n);
  std::vector<double> remainder(n);
  long long given = 0;
  for (size_t i = 0; i < n; ++i) {
    counts[i] = int(std::floor(share[i]));
    given += counts[i];
    remainder[i] = share[i] - counts[i];
  }
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return remainder[a] > remainder[b]; });
  for (size_t k = 0; k < n && given < extra; ++k)
    if (counts[order[k]] < caps[order[k]]) ++counts[order[k]], ++given;
  return counts;
}

std::vector<double> equal_priority_counts(const std::vector<float>& spread,
                                          const std::vector<int>& have, int max_spp,
                                          long long total, float power) {
  // value = spread / n^power >= lambda is n <= (spread / lambda)^(1/power) = level /
  // lambda^(1/power) with level = spread^(1/power): a bisection on lambda^(1/power).
  const bool step = !(power > 0);
  std::vector<double> low(spread.size()), level(spread.size());
  for (size_t i = 0; i < spread.size(); ++i) {
    low[i] = double(std::min(have[i], max_spp));
    level[i] = step ? double(spread[i]) : std::pow(double(spread[i]), 1.0 / double(power));
  }
  auto counts_at = [&](double lambda, std::vector<double>* out) {
    const double inverse = 1 / lambda;
    double sum = 0;
    for (size_t i = 0; i < spread.size(); ++i) {
      const double n = step ? (level[i] > lambda ? double(max_spp) : low[i])
                            : std::clamp(level[i] * inverse, low[i], double(max_spp));
      sum += n;
      if (out) (*out)[i] = n;
    }
    return sum;
  };
  // The sum falls as lambda grows; bisect on log lambda between a level where every pixel
  // with a spread is at max_spp and one where every pixel keeps what it has, until lambda is
  // known to 1e-9 of itself (each count then to 1e-9 of it: far below one sample).
  const double largest = level.empty() ? 0 : *std::max_element(level.begin(), level.end());
  double lo = std::log(1e-30), hi = std::log(std::max(largest, 1e-30)) + 1;
  while (hi - lo > 1e-9) {
    const double mid = 0.5 * (lo + hi);
    (counts_at(std::exp(mid), nullptr) > double(total) ? lo : hi) = mid;
  }
  std::vector<double> counts(spread.size());
  counts_at(std::exp(hi), &counts);
  return counts;
}

}  // namespace entropic
