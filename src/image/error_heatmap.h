// The picture of where two images differ: `entropic diff --out` and the regression report's
// heat maps, made by one function so that both show the same thing.
#pragma once

#include "image/colormap.h"
#include "image/image.h"
#include "image/metrics.h"

namespace entropic {

struct ErrorHeatmap {
  Image picture;       // the error map in thermal colours with its colour bar
  HeatmapRange range;  // the values at the colour bar's ends
};

// The per-pixel error of `test` against `reference` (error_map) as a heat map whose scale
// ends at mean + clamp_sigma standard deviations. Throws if the resolutions differ.
ErrorHeatmap error_heatmap(const Image& reference, const Image& test, ErrorMapKind kind,
                           float clamp_sigma);

}  // namespace entropic
