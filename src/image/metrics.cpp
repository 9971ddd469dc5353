#include "image/metrics.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace entropic {

namespace {

void check_same_size(const Image& reference, const Image& test) {
  if (reference.width() != test.width() || reference.height() != test.height())
    throw std::runtime_error(fmt::format("image sizes differ: reference is {}x{}, test is {}x{}",
                                         reference.width(), reference.height(), test.width(),
                                         test.height()));
}

int display_difference(const RGB& reference, const RGB& test, int c) {
  return int(to_display_8bit(test[c])) - int(to_display_8bit(reference[c]));
}

double relative_error(double reference, double test) {
  double d = test - reference;
  return d * d / (reference * reference + kRelativeMseEpsilon);
}

}  // namespace

double psnr_8bit(double rmse) { return 20 * std::log10(255 / rmse); }

ImageMetrics compare_images(const Image& reference, const Image& test) {
  check_same_size(reference, test);
  int64_t squared_8bit[3] = {0, 0, 0};  // integer sums are exact
  double linear = 0, relative = 0, reference_y = 0, test_y = 0;
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      RGB r = reference.rgb_at(x, y), t = test.rgb_at(x, y);
      reference_y += r.luminance();
      test_y += t.luminance();
      for (int c = 0; c < 3; ++c) {
        int d = display_difference(r, t, c);
        squared_8bit[c] += d * d;
        double dl = double(t[c]) - r[c];
        linear += dl * dl;
        relative += relative_error(r[c], t[c]);
      }
    }
  const double pixels = double(reference.width()) * reference.height();
  ImageMetrics m;
  for (int c = 0; c < 3; ++c) m.mse[c] = double(squared_8bit[c]) / pixels;
  m.rmse_a = std::sqrt((m.mse[0] + m.mse[1] + m.mse[2]) / 3);
  m.rmse_p = std::sqrt(0.2126 * m.mse[0] + 0.7152 * m.mse[1] + 0.0722 * m.mse[2]);
  m.psnr_a = psnr_8bit(m.rmse_a);
  m.psnr_p = psnr_8bit(m.rmse_p);
  m.mse_linear = linear / (3 * pixels);
  m.mse_relative = relative / (3 * pixels);
  m.mean_bias = test_y / reference_y - 1;
  return m;
}

std::vector<float> error_map(const Image& reference, const Image& test, ErrorMapKind kind) {
  check_same_size(reference, test);
  std::vector<float> map(size_t(reference.width()) * reference.height());
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      RGB r = reference.rgb_at(x, y), t = test.rgb_at(x, y);
      double sum = 0;
      for (int c = 0; c < 3; ++c) {
        if (kind == ErrorMapKind::Display8Bit) {
          int d = display_difference(r, t, c);
          sum += d * d;
        } else {
          sum += relative_error(r[c], t[c]);
        }
      }
      double mean = sum / 3;
      map[size_t(y) * reference.width() + x] =
          float(kind == ErrorMapKind::Display8Bit ? std::sqrt(mean) : mean);
    }
  return map;
}

std::string format_metrics(const ImageMetrics& m) {
  return fmt::format(
      "RMSEa         {:.6f}\n"
      "RMSEp         {:.6f}\n"
      "PSNRa         {:.4f} dB\n"
      "PSNRp         {:.4f} dB\n"
      "MSE R G B     {:.6f} {:.6f} {:.6f}  (8-bit)\n"
      "MSE linear    {:.6e}\n"
      "MSE relative  {:.6e}  (epsilon {})\n"
      "mean bias     {:+.4f}%  (mean luminance against the reference)\n",
      m.rmse_a, m.rmse_p, m.psnr_a, m.psnr_p, m.mse[0], m.mse[1], m.mse[2], m.mse_linear,
      m.mse_relative, kRelativeMseEpsilon, 100 * m.mean_bias);
}

namespace {
std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }
}  // namespace

std::string format_metrics_json(const ImageMetrics& m) {
  return fmt::format(
      "{{\"rmse_a\": {}, \"rmse_p\": {}, \"psnr_a\": {}, \"psnr_p\": {}, \"mse_r\": {}, "
      "\"mse_g\": {}, \"mse_b\": {}, \"mse_linear\": {}, \"mse_relative\": {}, "
      "\"relative_epsilon\": {}, \"mean_bias\": {}}}",
      json_number(m.rmse_a), json_number(m.rmse_p), json_number(m.psnr_a),
      json_number(m.psnr_p), json_number(m.mse[0]), json_number(m.mse[1]),
      json_number(m.mse[2]), json_number(m.mse_linear), json_number(m.mse_relative),
      json_number(kRelativeMseEpsilon), json_number(m.mean_bias));
}

}  // namespace entropic
