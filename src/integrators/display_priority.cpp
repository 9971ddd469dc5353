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

DisplayPriority::DisplayPriority(int width, int height, float exposure, float count_power,
                                 int tile_size)
    : width_(width),
      height_(height),
      tile_size_(tile_size),
      exposure_(exposure),
      count_power_(count_power),
      squared_spread_(size_t(width) * size_t(height), 0) {}

void DisplayPriority::record(int i, float criterion_value, int n, const ValueStats& luminance) {
  const double spread = double(display_slope(float(robust_mean(luminance)), exposure_)) *
                        criterion_value * std::pow(double(n), double(count_power_));
  squared_spread_[size_t(i)] = float(spread * spread);
}

void DisplayPriority::freeze() { frozen_ = squared_spread_; }

float DisplayPriority::priority(int i, int n) const {
  // Neighbours outside pixel i's tile count with their frozen spreads (once frozen).
  const int x = i % width_, y = i / width_;
  const int tx = x - x % tile_size_, ty = y - y % tile_size_;
  double sum = 0, weight = 0;
  for_neighbourhood_xy(width_, height_, x, y, [&](int nx, int ny) {
    const size_t j = size_t(ny) * size_t(width_) + size_t(nx);
    const double w = nx == x && ny == y ? kOwnWeight : 1.0;
    const bool live = frozen_.empty() || (nx >= tx && nx < tx + tile_size_ && ny >= ty &&
                                          ny < ty + tile_size_);
    sum += w * (live ? squared_spread_ : frozen_)[j];
    weight += w;
  });
  return float(std::sqrt(sum / weight) / n);
}

}  // namespace entropic
