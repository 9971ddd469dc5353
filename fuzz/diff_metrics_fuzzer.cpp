// libFuzzer target: `entropic diff`'s metrics, error maps and heat map on arbitrary pixel
// values (NaN, infinities, negatives and denormals included). The first two bytes give the
// size (1 to 64 pixels a side), the rest fills a reference and a test image.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "image/colormap.h"
#include "image/image.h"
#include "image/metrics.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  int width = data[0] % 64 + 1, height = data[1] % 64 + 1;
  entropic::Image reference = entropic::Image::rgb(width, height);
  entropic::Image test = entropic::Image::rgb(width, height);
  size_t bytes = (size - 2) / 2, floats = std::min(bytes / 4, reference.data().size());
  std::memcpy(reference.data().data(), data + 2, floats * 4);
  std::memcpy(test.data().data(), data + 2 + bytes, floats * 4);
  entropic::compare_images(reference, test);
  for (auto kind : {entropic::ErrorMapKind::Display8Bit, entropic::ErrorMapKind::LinearRelative}) {
    std::vector<float> errors = entropic::error_map(reference, test, kind);
    auto scale = entropic::HeatmapScale::clamp_at_sigma(3);
    entropic::heatmap_range(errors, scale);
    entropic::heatmap(errors, width, height, scale);
  }
  return 0;
}
