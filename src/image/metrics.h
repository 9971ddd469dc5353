// Image comparison: the thesis' RMSE/PSNR metrics (§4.4.5) and linear-space errors.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace entropic {

// The epsilon of the relative MSE, (I-R)^2 / (R^2 + epsilon), which keeps black reference
// pixels from dominating.
inline constexpr double kRelativeMseEpsilon = 1e-2;

struct ImageMetrics {
  // Per channel (R, G, B) on the 8-bit display scale [0, 255]. The thesis compared 8-bit
  // images, so both images are sRGB-encoded, clamped and rounded to integers first.
  double mse[3] = {0, 0, 0};
  double rmse_a = 0;  // sqrt of the channel MSEs' mean
  double rmse_p = 0;  // sqrt of the channel MSEs weighted by luminance (.2126, .7152, .0722)
  double psnr_a = 0;  // 20 log10(255 / RMSEa); infinite for identical 8-bit images
  double psnr_p = 0;
  // On the linear values, averaged over pixels and the three colour channels.
  double mse_linear = 0;
  double mse_relative = 0;
  // The test image's mean luminance (Y = .2126 R + .7152 G + .0722 B, linear) over the
  // reference's, minus 1: the signed bias of a renderer that should converge to the reference.
  double mean_bias = 0;
};

// Compares the colour channels (grey for one-channel images) of `test` against `reference`.
// Throws std::runtime_error if the resolutions differ.
ImageMetrics compare_images(const Image& reference, const Image& test);

// 20 log10(255 / rmse): the PSNR of an 8-bit RMSE (infinite when rmse is 0).
double psnr_8bit(double rmse);

enum class ErrorMapKind {
  Display8Bit,     // per-pixel RMSE over the colour channels on the 8-bit scale
  LinearRelative,  // per-pixel mean over channels of (I-R)^2 / (R^2 + kRelativeMseEpsilon)
};

// A per-pixel error map (row-major, width*height values), e.g. for heatmap().
std::vector<float> error_map(const Image& reference, const Image& test, ErrorMapKind kind);

// The metrics as aligned text lines ("inf" for identical images), and as one JSON object
// (infinite or NaN values are null, since JSON has no infinity).
std::string format_metrics(const ImageMetrics& m);
std::string format_metrics_json(const ImageMetrics& m);

}  // namespace entropic
