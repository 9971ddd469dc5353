// False-colour pictures of scalar maps (error maps, sampling densities, contrast), with a
// colour bar, for looking at per-pixel quantities the way the thesis plots them.
#pragma once

#include <vector>

#include "core/rgb.h"
#include "image/image.h"

namespace entropic {

// A thermal scale: black, indigo, magenta, red, orange, yellow, white, with luminance rising
// monotonically. t is clamped to [0,1]; the result is display-encoded (sRGB) colour.
RGB thermal_colormap(float t);

// How a map's values are spread over the colour scale.
struct HeatmapScale {
  // Fixed range when min < max; otherwise [smallest value, min(largest, mean + k sigma)], with
  // mean and sigma (population standard deviation) over the finite values. The clamp keeps a
  // few outliers from washing out the rest, as the thesis does for its sampling-density maps.
  float min = 0, max = 0;
  float sigma_clamp = 3;  // k; infinity disables the clamp

  static HeatmapScale fixed(float lo, float hi) { return {lo, hi, 0}; }
  static HeatmapScale clamp_at_sigma(float k = 3) { return {0, 0, k}; }
};

struct HeatmapRange {
  float min = 0, max = 0;
};

// The value range `scale` picks for `values` (non-finite values are ignored).
HeatmapRange heatmap_range(const std::vector<float>& values, const HeatmapScale& scale);

// A w x h map (row-major, values.size() == w*h) in thermal colours, values outside the range
// clamped to its ends, with a vertical colour bar on the right (top = range max, bottom = min)
// and tick marks at every quarter of the range. The result is a linear RGB image.
Image heatmap(const std::vector<float>& values, int w, int h, HeatmapScale scale);

// Draws contour lines into the map part of a heatmap() picture of the same values: black where
// a pixel and its right or lower neighbour fall on different sides of one of the `levels` - 1
// values that split `range` evenly. Non-finite values draw nothing.
void draw_contours(Image& picture, const std::vector<float>& values, int w, int h,
                   HeatmapRange range, int levels);

}  // namespace entropic
