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
// A pixel's linear error counts this much (squared) beside its display error: without it a
// pixel at or above display white got nothing however noisy (the office's window and lamps
// carried most of its linear error). On bench/criteria.sh's scenes at 60 spp, seed 0, 0.01
// lowered linear MSE by 23% on the office and 35% on the Cornell box for +0.6% RMSEa, and
// left thesis-rt as it was; 0.03 lowered the office's linear MSE by 31% for +1.6% RMSEa.
constexpr double kLinearWeight = 0.01;


}  // namespace

double count_factor(int n, float p) {
  if (p == 1) return n;
  if (p == 0.5f) return std::sqrt(double(n));
  if (p == 0) return 1;
  return std::pow(double(n), double(p));
}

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
  const double slope = display_slope(float(robust_mean(luminance)), exposure_);
  const double spread = std::sqrt(slope * slope + kLinearWeight) * criterion_value *
                        count_factor(n, count_power_);
  const float squared = float(spread * spread);
  if (!pooled_.empty()) {
    // Its neighbours in the same tile see the change; those in other tiles keep the frozen one.
    const double change = double(squared) - double(squared_spread_[size_t(i)]);
    const int x = i % width_, y = i / width_;
    const int tx = x - x % tile_size_, ty = y - y % tile_size_;
    for_neighbourhood_xy(width_, height_, x, y, [&](int nx, int ny) {
      if (nx >= tx && nx < tx + tile_size_ && ny >= ty && ny < ty + tile_size_)
        pooled_[size_t(ny) * size_t(width_) + size_t(nx)] +=
            (nx == x && ny == y ? kOwnWeight : 1.0) * change;
    });
  }
  squared_spread_[size_t(i)] = squared;
}

void DisplayPriority::freeze() {
  pooled_.assign(squared_spread_.size(), 0);
  weight_.assign(squared_spread_.size(), 0);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const size_t i = size_t(y) * size_t(width_) + size_t(x);
      for_neighbourhood_xy(width_, height_, x, y, [&](int nx, int ny) {
        const double w = nx == x && ny == y ? kOwnWeight : 1.0;
        pooled_[i] += w * squared_spread_[size_t(ny) * size_t(width_) + size_t(nx)];
        weight_[i] += w;
      });
    }
}

float DisplayPriority::priority(int i, int n) const {
  // Rounding in the running sums may leave a tiny negative where every spread is 0.
  return float(std::sqrt(std::max(pooled_[size_t(i)], 0.0) / weight_[size_t(i)]) / n);
}

}  // namespace entropic
