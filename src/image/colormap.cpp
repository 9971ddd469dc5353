#include "image/colormap.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/math.h"

namespace entropic {

namespace {

struct ControlPoint {
  float t;
  RGB colour;  // display-encoded sRGB
};

// Chosen so that luminance (in display values) rises at every step: 0, .057, .171, .277, .606,
// .871, 1; a scale whose brightness is monotone reads correctly in grey print too.
constexpr ControlPoint kThermal[] = {
    {0.00f, {0.00f, 0.00f, 0.00f}},  // black
    {0.15f, {0.10f, 0.00f, 0.50f}},  // indigo
    {0.35f, {0.60f, 0.00f, 0.60f}},  // magenta
    {0.55f, {0.90f, 0.10f, 0.20f}},  // red
    {0.75f, {1.00f, 0.55f, 0.00f}},  // orange
    {0.90f, {1.00f, 0.90f, 0.20f}},  // yellow
    {1.00f, {1.00f, 1.00f, 1.00f}},  // white
};

RGB decode_rgb(const RGB& c) { return {srgb_decode(c.r), srgb_decode(c.g), srgb_decode(c.b)}; }

}  // namespace

RGB thermal_colormap(float t) {
  if (!(t > 0)) return kThermal[0].colour;  // also NaN
  for (size_t i = 1; i < std::size(kThermal); ++i) {
    const ControlPoint& a = kThermal[i - 1];
    const ControlPoint& b = kThermal[i];
    if (t <= b.t) {
      float u = (t - a.t) / (b.t - a.t);
      return a.colour * (1 - u) + b.colour * u;
    }
  }
  return kThermal[std::size(kThermal) - 1].colour;
}

HeatmapRange heatmap_range(const std::vector<float>& values, const HeatmapScale& scale) {
  if (scale.min < scale.max) return {scale.min, scale.max};
  if (!(scale.sigma_clamp >= 0))
    throw std::invalid_argument(
        fmt::format("heat map sigma clamp must be >= 0, got {}", scale.sigma_clamp));
  double sum = 0, sum_sq = 0;
  float lo = kInfinity, hi = -kInfinity;
  size_t n = 0;
  for (float v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    sum_sq += double(v) * v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    ++n;
  }
  if (n == 0) return {0, 0};
  double mean = sum / n;
  double sigma = std::sqrt(std::max(0.0, sum_sq / n - mean * mean));
  if (std::isfinite(scale.sigma_clamp))
    hi = float(std::min<double>(hi, mean + scale.sigma_clamp * sigma));
  return {lo, hi};
}

Image heatmap(const std::vector<float>& values, int w, int h, HeatmapScale scale) {
  if (w < 1 || h < 1 || values.size() != size_t(w) * h)
    throw std::invalid_argument(
        fmt::format("heat map of {} values cannot be {}x{}", values.size(), w, h));
  const HeatmapRange range = heatmap_range(values, scale);
  const float span = range.max - range.min;
  auto colour_of = [&](float v) {
    return decode_rgb(thermal_colormap(span > 0 ? (v - range.min) / span : 0));
  };

  // Layout: map | gap | bar | ticks, all as tall as the map.
  const int gap = std::max(2, h / 64), bar = std::max(4, h / 16), tick = std::max(2, bar / 2);
  const int bar_x = w + gap;
  Image image = Image::rgb(w + gap + bar + tick, h);
  const RGB background = decode_rgb(RGB(0.5f));
  for (int y = 0; y < h; ++y)
    for (int x = w; x < image.width(); ++x) image.set_rgb(x, y, background);

  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.set_rgb(x, y, colour_of(values[size_t(y) * w + x]));

  for (int y = 0; y < h; ++y) {
    float t = h > 1 ? 1 - float(y) / float(h - 1) : 1;
    RGB c = decode_rgb(thermal_colormap(t));
    for (int x = bar_x; x < bar_x + bar; ++x) image.set_rgb(x, y, c);
  }
  for (int q = 0; q <= 4; ++q) {
    int y = int(std::lround((1 - q / 4.0) * (h - 1)));
    for (int x = bar_x + bar; x < image.width(); ++x) image.set_rgb(x, y, RGB(1));
  }
  return image;
}

void draw_contours(Image& picture, const std::vector<float>& values, int w, int h,
                   HeatmapRange range, int levels) {
  const float span = range.max - range.min;
  if (!(span > 0) || levels < 2) return;
  auto band = [&](int x, int y) {
    float v = values[size_t(y) * w + x];
    if (!std::isfinite(v)) return -1;
    return std::clamp(int(std::floor((v - range.min) / span * levels)), 0, levels - 1);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int b = band(x, y);
      if (b < 0) continue;
      bool edge = (x + 1 < w && band(x + 1, y) >= 0 && band(x + 1, y) != b) ||
                  (y + 1 < h && band(x, y + 1) >= 0 && band(x, y + 1) != b);
      if (edge) picture.set_rgb(x, y, RGB(0));
    }
}

}  // namespace entropic
