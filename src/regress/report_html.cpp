// The report page: a summary table, then the cases, failing ones first, each with its
// reference, render, error heat map (and sampling density) side by side.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "regress/junit.h"
#include "regress/report.h"

namespace entropic {

namespace {

constexpr const char* kStyle = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 24px; color: #222; background: #fafafa; }
h1 { font-size: 20px; margin: 0 0 12px; }
h2 { font-size: 16px; margin: 28px 0 8px; }
table { border-collapse: collapse; margin: 8px 0; background: #fff; }
th, td { border: 1px solid #ccc; padding: 4px 10px; text-align: right; }
th { background: #eee; }
td.name, th.name { text-align: left; }
.pass { color: #176b2c; } .fail, .error { color: #b00020; font-weight: bold; }
td.bad { background: #fde2e4; } td.good { background: #e3f4e6; }
.summary td { font-size: 18px; font-weight: bold; }
.case { border-top: 2px solid #ddd; padding-top: 4px; }
.images { display: flex; flex-wrap: wrap; gap: 16px; }
figure { margin: 0; }
figure img { height: 220px; image-rendering: pixelated; border: 1px solid #999; }
figcaption { font-size: 12px; color: #555; max-width: 320px; }
pre { background: #fff; border: 1px solid #ccc; padding: 8px; white-space: pre-wrap; }
)";

std::string status_class(CaseStatus s) {
  return s == CaseStatus::Passed ? "pass" : s == CaseStatus::Failed ? "fail" : "error";
}

std::string number(double x, int decimals) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:.{}f}", x, decimals);
}

// A metric's cell, coloured when a bound judges it.
std::string metric_cell(const CaseResult& c, const std::string& key, const std::string& text) {
  for (const BoundCheck& b : c.checks)
    if (b.key == key)
      return fmt::format("<td class=\"{}\">{} <small>({} {})</small></td>", b.passed ? "good" : "bad",
                         text, b.at_least ? "&ge;" : "&le;",
                         // the bias is shown in percent, its bound too
                         key == "mean_bias_max" ? fmt::format("{:.4g}%", 100 * b.limit)
                                                : fmt::format("{:.4g}", b.limit));
  return fmt::format("<td>{}</td>", text);
}

std::string metric_cells(const CaseResult& c) {
  if (c.status == CaseStatus::Error) return "<td colspan=\"4\">&mdash;</td>";
  const ImageMetrics& m = c.metrics;
  return metric_cell(c, "psnr_p_min", number(m.psnr_p, 2)) +
         metric_cell(c, "rmse_p_max", number(m.rmse_p, 3)) +
         metric_cell(c, "mse_relative_max", fmt::format("{:.4g}", m.mse_relative)) +
         metric_cell(c, "mean_bias_max", fmt::format("{:+.3f}%", 100 * m.mean_bias));
}

std::string figure(const std::string& file, const std::string& caption) {
  return fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                     xml_escape(file), xml_escape(caption), caption);
}

std::string case_section(const CaseResult& c, const CaseImages& images) {
  std::string html = fmt::format(
      "<section class=\"case\" id=\"case-{0}\">\n<h2><span class=\"{1}\">{2}</span> {0}</h2>\n"
      "<p>scene <code>{3}</code>, reference <code>{4}</code>, {5:.2f} s",
      xml_escape(c.name), status_class(c.status), status_word(c.status), xml_escape(c.scene),
      xml_escape(c.reference), c.seconds);
  if (c.status == CaseStatus::Error)
    return html + fmt::format("</p>\n<pre>{}</pre>\n</section>\n", xml_escape(c.message));
  html += fmt::format(", {}&times;{} px, {:.4g} spp{}{}</p>\n", c.width, c.height, c.spp,
                      c.adaptive ? " (adaptive)" : "",
                      c.runs.size() > 1 ? fmt::format(", mean of {} seeds", c.runs.size()) : "");
  html += "<table><tr><th>PSNRp dB</th><th>RMSEp</th><th>relative MSE</th><th>mean bias</th>"
          "<th>PSNRa dB</th><th>RMSEa</th><th>linear MSE</th></tr>\n<tr>" +
          metric_cells(c) +
          fmt::format("<td>{}</td><td>{}</td><td>{:.4g}</td></tr></table>\n",
                      number(c.metrics.psnr_a, 2), number(c.metrics.rmse_a, 3),
                      c.metrics.mse_linear);
  if (c.runs.size() > 1) {
    html += "<table><tr><th>seed</th><th>PSNRp dB</th><th>RMSEp</th><th>mean bias</th><th>s</th></tr>\n";
    for (const RunResult& r : c.runs)
      html += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.3f}</td><td>{:+.3f}%</td><td>{:.2f}</td></tr>\n",
                          r.seed ? std::to_string(*r.seed) : "scene's", number(r.metrics.psnr_p, 2),
                          r.metrics.rmse_p, 100 * r.metrics.mean_bias, r.seconds);
    html += "</table>\n";
  }
  if (!images.render.empty()) {
    html += "<div class=\"images\">\n" + figure(images.reference, "reference") +
            figure(images.render, c.runs.size() > 1 ? "render (first seed)" : "render") +
            figure(images.error, fmt::format("8-bit RMSE per pixel, colour bar {:.3g} .. {:.3g} "
                                             "(mean + 3&sigma;)",
                                             images.error_range.min, images.error_range.max));
    if (!images.spp.empty())
      html += figure(images.spp, fmt::format("samples per pixel, colour bar {:.4g} .. {:.4g}",
                                             images.spp_range.min, images.spp_range.max));
    html += "</div>\n";
  }
  return html + "</section>\n";
}

}  // namespace

std::string report_html(const SuiteResult& r, const std::vector<CaseImages>& images) {
  // Failing cases first, each group in suite order.
  std::vector<size_t> order(r.cases.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return (r.cases[a].status != CaseStatus::Passed) > (r.cases[b].status != CaseStatus::Passed);
  });
  const std::string suite = xml_escape(std::filesystem::path(r.suite).filename().string());
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<title>entropic regress: {0}</title>\n<style>{1}</style></head>\n<body>\n"
      "<h1>entropic regress: {0}</h1>\n"
      "<table class=\"summary\"><tr><th>cases</th><th>passed</th><th>failed</th><th>errors</th>"
      "<th>time</th></tr>\n<tr><td id=\"summary-cases\">{2}</td>"
      "<td id=\"summary-passed\" class=\"pass\">{3}</td><td id=\"summary-failed\" class=\"{6}\">{4}</td>"
      "<td id=\"summary-errors\" class=\"{7}\">{5}</td><td>{8:.1f} s</td></tr></table>\n",
      suite, kStyle, r.cases.size(), r.count(CaseStatus::Passed), r.count(CaseStatus::Failed),
      r.count(CaseStatus::Error), r.count(CaseStatus::Failed) ? "fail" : "",
      r.count(CaseStatus::Error) ? "error" : "", r.seconds);
  html += "<table><tr><th class=\"name\">case</th><th>status</th><th>PSNRp dB</th><th>RMSEp</th>"
          "<th>relative MSE</th><th>mean bias</th><th>time s</th><th>spp</th></tr>\n";
  for (size_t i : order) {
    const CaseResult& c = r.cases[i];
    html += fmt::format(
        "<tr><td class=\"name\"><a href=\"#case-{0}\">{0}</a></td><td class=\"{1}\">{2}</td>{3}"
        "<td>{4:.2f}</td><td>{5}</td></tr>\n",
        xml_escape(c.name), status_class(c.status), status_word(c.status), metric_cells(c),
        c.seconds, c.status == CaseStatus::Error ? "&mdash;" : fmt::format("{:.4g}", c.spp));
  }
  html += "</table>\n";
  for (size_t i : order) html += case_section(r.cases[i], images[i]);
  return html + "</body></html>\n";
}

}  // namespace entropic
