#include "regress/report.h"

#include <filesystem>

#include "core/file_path.h"
#include "image/error_heatmap.h"
#include "regress/junit.h"
#include "regress/results_json.h"

namespace entropic {

namespace {

// The render's "spp" channel (the film's sampling-density map), as the film's own maps show it.
std::vector<float> spp_channel(const Image& render) {
  const int channel = render.channel_index("spp");
  if (channel < 0) return {};
  std::vector<float> values;
  values.reserve(size_t(render.width()) * render.height());
  for (int y = 0; y < render.height(); ++y)
    for (int x = 0; x < render.width(); ++x) values.push_back(render.at(x, y, channel));
  return values;
}

CaseImages write_case_images(const std::filesystem::path& dir, const CaseResult& c) {
  CaseImages images;
  if (c.status == CaseStatus::Error || c.render.width() == 0) return images;
  images.reference = c.name + ".reference.png";
  images.render = c.name + ".render.png";
  images.error = c.name + ".error.png";
  write_image((dir / images.reference).string(), c.reference_image);
  write_image((dir / images.render).string(), c.render);
  ErrorHeatmap error = error_heatmap(c.reference_image, c.render, ErrorMapKind::Display8Bit, 3);
  images.error_range = error.range;
  write_image((dir / images.error).string(), error.picture);
  const std::vector<float> spp = spp_channel(c.render);
  if (c.adaptive && !spp.empty()) {
    const HeatmapScale scale = HeatmapScale::clamp_at_sigma(3);
    images.spp = c.name + ".spp.png";
    images.spp_range = heatmap_range(spp, scale);
    write_image((dir / images.spp).string(), heatmap(spp, c.render.width(), c.render.height(), scale));
  }
  return images;
}

}  // namespace

void write_report(const std::string& dir, const SuiteResult& result) {
  std::filesystem::create_directories(dir);
  std::vector<CaseImages> images;
  for (const CaseResult& c : result.cases) images.push_back(write_case_images(dir, c));
  const std::filesystem::path d(dir);
  write_text_file((d / "results.json").string(), results_json(result).dump(2) + "\n");
  write_text_file((d / "junit.xml").string(), junit_xml(result));
  write_text_file((d / "index.html").string(), report_html(result, images));
}

}  // namespace entropic
