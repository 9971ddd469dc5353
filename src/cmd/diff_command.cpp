#include "cmd/diff_command.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "image/error_heatmap.h"
#include "image/image.h"
#include "image/metrics.h"

namespace entropic {

namespace {

struct DiffOptions {
  std::string reference, test, heatmap_file;
  bool linear_heatmap = false;
  bool json = false;
  double threshold = 0;
  bool has_threshold = false;
  float clamp_sigma = 3;
};

std::string heatmap_description(const DiffOptions& o) {
  return o.linear_heatmap ? "linear relative squared error" : "8-bit RMSE";
}

int run_diff(const DiffOptions& o) {
  if (!o.heatmap_file.empty()) check_image_writable(o.heatmap_file);
  const Image reference = read_image(o.reference);
  const Image test = read_image(o.test);
  const ImageMetrics m = compare_images(reference, test);

  HeatmapRange range;
  if (!o.heatmap_file.empty()) {
    const auto kind = o.linear_heatmap ? ErrorMapKind::LinearRelative : ErrorMapKind::Display8Bit;
    ErrorHeatmap map = error_heatmap(reference, test, kind, o.clamp_sigma);
    range = map.range;
    write_image(o.heatmap_file, map.picture);
  }
  const bool passed = !o.has_threshold || m.psnr_p >= o.threshold;

  if (o.json) {
    std::string extra;
    if (!o.heatmap_file.empty())
      extra += fmt::format(", \"heatmap_min\": {}, \"heatmap_max\": {}", range.min, range.max);
    if (o.has_threshold)
      extra += fmt::format(", \"threshold\": {}, \"passed\": {}", o.threshold, passed);
    fmt::print("{{\"width\": {}, \"height\": {}, \"metrics\": {}{}}}\n", reference.width(),
               reference.height(), format_metrics_json(m), extra);
  } else {
    fmt::print("reference     {} ({}x{})\ntest          {}\n{}", o.reference, reference.width(),
               reference.height(), o.test, format_metrics(m));
    if (!o.heatmap_file.empty())
      fmt::print("heat map      {}: {} per pixel, colour scale {} .. {} (mean + {} sigma)\n",
                 o.heatmap_file, heatmap_description(o), range.min, range.max, o.clamp_sigma);
    if (o.has_threshold)
      fmt::print("threshold     PSNRp {:.4f} dB {} {} dB: {}\n", m.psnr_p, passed ? ">=" : "<",
                 o.threshold, passed ? "pass" : "FAIL");
  }
  return passed ? 0 : 1;
}

}  // namespace

CLI::App* add_diff_command(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<DiffOptions>();
  CLI::App* diff = app.add_subcommand(
      "diff",
      "Compare TEST against REFERENCE: RMSEa/RMSEp/PSNRa/PSNRp on 8-bit sRGB values (as the "
      "thesis does), per-channel 8-bit MSE, and linear and relative MSE");
  diff->add_option("reference", o->reference, "reference image")->required();
  diff->add_option("test", o->test, "image to compare")->required();
  diff->add_option("--out", o->heatmap_file,
                   "write a per-pixel error heat map with a colour bar (format by extension)");
  diff->add_flag("--linear", o->linear_heatmap,
                 "heat map of the linear relative squared error (I-R)^2/(R^2+0.01) instead of "
                 "the 8-bit RMSE; the printed metrics are the same");
  // CLI11's number checks let NaN through (every comparison with it is false).
  const CLI::Validator not_nan(
      [](std::string& text) {
        return std::isnan(std::strtod(text.c_str(), nullptr)) ? "NaN is not a number here"
                                                               : std::string();
      },
      "", "not NaN");
  const CLI::Validator non_negative(
      [](std::string& text) {
        return std::strtod(text.c_str(), nullptr) >= 0 ? std::string()
                                                        : "must be a number >= 0, got " + text;
      },
      "", "non-negative");
  CLI::Option* threshold =
      diff->add_option("--threshold", o->threshold,
                       "exit with status 1 when PSNRp (dB) is lower (inf: the same 8-bit "
                       "display values)")
          ->check(not_nan);
  diff->add_option("--clamp-sigma", o->clamp_sigma,
                   "heat map colour scale ends at mean + K sigma of the errors")
      ->check(non_negative)
      ->capture_default_str();
  diff->add_flag("--json", o->json, "print the results as one JSON object");
  run = [o, threshold] {
    o->has_threshold = threshold->count() > 0;
    return run_diff(*o);
  };
  return diff;
}

}  // namespace entropic
