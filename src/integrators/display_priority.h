// How the adaptive sampler's display preset (samplers/adaptive_sampling.h) ranks pixels for
// the next batch: by the error a viewer would see, per sample, falling as 1/n:
//   priority_i = sqrt(weighted mean over the 3x3 neighbourhood j of spread_j^2) / n_i
//   spread_j   = slope_j * value_j * n_j^p
// value_j is the criterion's value of pixel j with its n_j samples and p the criterion's
// count_power(), so spread_j no longer falls with n (for cs-sqrt it is the standard deviation
// of the luminance). slope_j is sqrt(s^2 + c), s the slope of the film's response (exposure,
// then sRGB) at the pixel's robust mean luminance (0 at or above display white) and c the
// weight of linear error.
//
// Why each part:
//   - 1/n: the next b samples lower a pixel's squared error by sigma^2 b / (n (n + b)), so
//     giving batches to the highest sigma / n minimises the image's summed squared error
//     (Neyman allocation); every criterion gets it, so none feeds the same pixels to maxspp.
//   - slope: images are judged on display values; a linear error in a dark pixel shows more,
//     and none shows in a pixel that is white anyway (a light seen directly).
//   - robust mean (without the largest sample): one firefly must not move the slope.
//   - a small weight for the linear error besides the display one (display_priority.cpp):
//     a pixel above white still gets samples when its linear noise is large.
//   - the neighbours, the pixel itself weighted 1/8 of each of them: a pixel's sample count
//     then depends little on its own samples, which bounds the bias of stopping on them (Kirk
//     and Arvo: pixels stopped early are the ones whose samples happened to miss the rare
//     bright paths), and 8 spread estimates are less noisy than one.
//
// After the first pass the image is refined tile by tile, each tile on its own thread with no
// rounds in common (integrators/adaptive_render.cpp). A tile then cannot read the spreads of
// another tile's pixels while they change, so once freeze() is called a neighbour in another
// tile counts with the spread it had then (after the first pass): every tile's result depends
// only on the first pass and its own samples, whatever the thread count and the order of tiles.
#pragma once

#include <algorithm>
#include <vector>

#include "criteria/value_stats.h"

namespace entropic {

// Calls f(nx, ny) for pixel (x, y) of a width x height image and each of its 8 neighbours
// (nx, ny) inside it.
template <typename F>
void for_neighbourhood_xy(int width, int height, int x, int y, F f) {
  for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, height - 1); ++ny)
    for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, width - 1); ++nx) f(nx, ny);
}

// Calls f(j) for pixel i of a width x height image and each of its 8 neighbours j inside it.
template <typename F>
void for_neighbourhood(int width, int height, int i, F f) {
  for_neighbourhood_xy(width, height, i % width, i / width,
                       [&](int nx, int ny) { f(ny * width + nx); });
}

// n^p for the criteria's count powers without pow() at every batch (1, 1/2 and 0 are all
// that the criteria declare; others still work).
double count_factor(int n, float p);

// The mean without the largest value (the plain mean for fewer than two values).
double robust_mean(const ValueStats& v);

// d display / d radiance of a film writing `exposure` * L as sRGB, at radiance `luminance`;
// 0 at or above display white (exposure * luminance >= 1).
float display_slope(float luminance, float exposure);

class DisplayPriority {
 public:
  // Tiles of tile_size x tile_size pixels from the image's corner.
  DisplayPriority(int width, int height, float exposure, float count_power, int tile_size);

  // Records pixel i's criterion value with n samples and its luminance statistics. Different
  // threads may record pixels of different tiles at once.
  void record(int i, float criterion_value, int n, const ValueStats& luminance);
  // From now on, neighbours in another tile count with the spreads recorded so far. Called
  // once the first samples of every pixel are recorded, and again whenever no tile is being
  // refined.
  void freeze();
  // The priority of pixel i with n samples, from the spreads recorded for its neighbourhood
  // (after freeze()).
  float priority(int i, int n) const;

 private:
  int width_, height_, tile_size_;
  float exposure_, count_power_;
  std::vector<float> squared_spread_;  // per pixel
  // Per pixel after freeze(): the weighted sum of its neighbourhood's squared spreads (those
  // in other tiles as frozen), kept up to date by record(), and the sum of the weights.
  std::vector<double> pooled_, weight_;
};

}  // namespace entropic
