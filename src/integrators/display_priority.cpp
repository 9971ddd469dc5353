#include "integrators/display_priority.h"

#include <cmath>

#include "image/image.h"

namespace entropic {

namespace {

// The pixel's own spread counts this much against each neighbour's. More chases a pixel's own
// fireflies (lower error) at the price of the bias of stopping on its own samples: on
// bench/criteria.sh's thesis-rt at 60 spp, 0 gave RMSEa 5.73 and a mean bias of -0.13%,
// 1/8 gave 5.3 and -0.4%, 1/4 gave 5.18 and -0.55%, 1 gave 4.82 and -1.0%.
constexpr double kOwnWeight = 0.125;

}  // namespace

double robust_mean(const ValueStats& v) {
  if (v.count < 2) return v.mean();
  return (v.sum - v.max) / (v.count - 1);
}

float display_slope(float luminance, float exposure) {
  const float displayed = exposure * luminance;
  if (displayed >= 1) return 0;
  return exposure * srgb_encode_slope(displayed);
}

DisplayPriority::DisplayPriority(int width, int height, float exposure, float count_power)
    : width_(width),
      height_(height),
      exposure_(exposure),
      count_power_(count_power),
      squared_spread_(size_t(width) * size_t(height), 0) {}

void DisplayPriority::record(int i, float criterion_value, int n, const ValueStats& luminance) {
  const double spread = double(display_slope(float(robust_mean(luminance)), exposure_)) *
                        criterion_value * std::pow(double(n), double(count_power_));
  squared_spread_[size_t(i)] = float(spread * spread);
}

float DisplayPriority::priority(int i, int n) const {
  double sum = 0, weight = 0;
  for_neighbourhood(width_, height_, i, [&](int j) {
    const double w = j == i ? kOwnWeight : 1.0;
    sum += w * squared_spread_[size_t(j)];
    weight += w;
  });
  return float(std::sqrt(sum / weight) / n);
}

}  // namespace entropic
