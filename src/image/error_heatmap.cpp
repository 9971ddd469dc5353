#include "image/error_heatmap.h"

namespace entropic {

ErrorHeatmap error_heatmap(const Image& reference, const Image& test, ErrorMapKind kind,
                           float clamp_sigma) {
  const std::vector<float> errors = error_map(reference, test, kind);
  const HeatmapScale scale = HeatmapScale::clamp_at_sigma(clamp_sigma);
  return {heatmap(errors, reference.width(), reference.height(), scale),
          heatmap_range(errors, scale)};
}

}  // namespace entropic
