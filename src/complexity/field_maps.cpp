#include "complexity/field_maps.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "image/colormap.h"
#include "image/image.h"

namespace entropic {

namespace {

// The contour levels: eight bands, twice the colour bar's four tick intervals.
constexpr int kContourBands = 8;

float field_value(const PointComplexity& p, int field) {
  if (p.lost == p.rays) return std::numeric_limits<float>::quiet_NaN();
  switch (field) {
    case 0: return float(p.entropy);
    case 1: return float(p.information);
    case 2: return float(p.cross_entropy);
    case 3: return float(p.continuous);
    case 4: return float(p.distance);
    default: return float(p.orientation);
  }
}

}  // namespace

std::vector<std::string> field_names() {
  return {"Hp", "Ip", "Hc", "Icp", "Icp_distance", "Icp_orientation"};
}

std::vector<std::string> field_map_files(const std::string& prefix) {
  std::vector<std::string> files = {prefix + ".exr"};
  for (const std::string& name : field_names()) files.push_back(prefix + "." + name + ".png");
  return files;
}

std::vector<FieldRange> write_field_maps(const FieldGrid& grid, const std::string& prefix,
                                         int scale) {
  const int w = grid.slice.width, h = grid.slice.height;
  const std::vector<std::string> names = field_names(), files = field_map_files(prefix);
  Image exr(w, h, names);
  std::vector<FieldRange> ranges;
  for (int f = 0; f < int(names.size()); ++f) {
    std::vector<float> values(size_t(w) * h);
    for (size_t i = 0; i < values.size(); ++i) values[i] = field_value(grid.fields[i], f);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) exr.at(x, y, f) = values[size_t(y) * w + x];

    // The map scaled up by pixel replication, so that small grids make readable pictures.
    const int W = w * scale, H = h * scale;
    std::vector<float> big(size_t(W) * H);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) big[size_t(y) * W + x] = values[size_t(y / scale) * w + x / scale];
    // The whole range is reported, as the thesis' figures give it; the colours end at
    // mean + 3 sigma, so that the few points next to a surface (where I^c_p grows without
    // bound as r -> 0) do not wash out the rest.
    HeatmapRange range =
        heatmap_range(values, HeatmapScale::clamp_at_sigma(std::numeric_limits<float>::infinity()));
    HeatmapRange shown = heatmap_range(values, HeatmapScale::clamp_at_sigma(3));
    Image picture = heatmap(big, W, H, HeatmapScale::fixed(shown.min, shown.max));
    draw_contours(picture, big, W, H, shown, kContourBands);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (!std::isfinite(big[size_t(y) * W + x])) picture.set_rgb(x, y, RGB(0.2f));
    write_image(files[f + 1], picture);
    ranges.push_back({names[f], range.min, range.max});
  }
  write_image(files[0], exr);
  return ranges;
}

}  // namespace entropic
