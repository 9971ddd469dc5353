#include "regress/run_suite.h"

#include <fmt/format.h>
#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "core/progress.h"

namespace entropic {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

ImageMetrics mean_metrics(const std::vector<RunResult>& runs) {
  ImageMetrics mean;
  const double n = double(runs.size());
  for (const RunResult& r : runs) {
    const ImageMetrics& m = r.metrics;
    for (int c = 0; c < 3; ++c) mean.mse[c] += m.mse[c] / n;
    mean.rmse_a += m.rmse_a / n;
    mean.rmse_p += m.rmse_p / n;
    mean.psnr_a += m.psnr_a / n;
    mean.psnr_p += m.psnr_p / n;
    mean.mse_linear += m.mse_linear / n;
    mean.mse_relative += m.mse_relative / n;
    mean.mean_bias += m.mean_bias / n;
  }
  return mean;
}

std::vector<std::optional<int>> case_seeds(const SuiteCase& c) {
  if (c.seeds.empty()) return {std::nullopt};
  return {c.seeds.begin(), c.seeds.end()};
}

}  // namespace

std::vector<const SuiteCase*> select_cases(const Suite& suite, const std::string& only) {
  std::vector<const SuiteCase*> selected;
  for (const SuiteCase& c : suite.cases)
    if (only.empty() || fnmatch(only.c_str(), c.name.c_str(), 0) == 0) selected.push_back(&c);
  return selected;
}

CaseResult run_case(const SuiteCase& c, SceneCache& scenes, bool keep_images,
                    ProgressShare progress) {
  const auto t0 = std::chrono::steady_clock::now();
  CaseResult r;
  r.name = c.name;
  r.scene = c.scene;
  r.reference = c.reference;
  try {
    // Checked first, so that a missing reference costs no render.
    std::error_code ec;
    if (!std::filesystem::exists(c.reference, ec))
      throw std::runtime_error(fmt::format(
          "reference '{}' does not exist (entropic regress --update-references renders it)",
          c.reference));
    Image reference = read_image(c.reference);
    const SceneDescription& scene = scenes.get(c.scene);
    const std::vector<std::optional<int>> seeds = case_seeds(c);
    for (const std::optional<int>& seed : seeds) {
      SceneOverrides o = c.overrides;
      o.seed = seed;
      o.maps = keep_images;  // the sampling-density map, for adaptive cases
      RenderedImage rendered = render_in_memory(
          scene, o, {progress.parent, progress.share / (long long)seeds.size()});
      const double area = double(rendered.image.width()) * rendered.image.height();
      r.runs.push_back({seed, compare_images(reference, rendered.image), rendered.stats.seconds,
                        area > 0 ? double(rendered.stats.camera_samples) / area : 0});
      if (r.runs.size() == 1) {
        r.width = rendered.image.width();
        r.height = rendered.image.height();
        r.adaptive = rendered.adaptive;
        if (keep_images) r.render = std::move(rendered.image);
      }
    }
    r.metrics = mean_metrics(r.runs);
    for (const RunResult& run : r.runs) r.spp += run.spp / double(r.runs.size());
    r.checks = check_bounds(c.bounds, r.metrics);
    const bool passed =
        std::all_of(r.checks.begin(), r.checks.end(), [](const BoundCheck& b) { return b.passed; });
    r.status = passed ? CaseStatus::Passed : CaseStatus::Failed;
    if (keep_images) r.reference_image = std::move(reference);
  } catch (const std::exception& e) {
    r.status = CaseStatus::Error;
    r.message = e.what();
    r.runs.clear();
    r.checks.clear();
  }
  r.seconds = seconds_since(t0);
  return r;
}

SuiteResult run_suite(const Suite& suite, const RunSuiteOptions& options, std::FILE* out) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<const SuiteCase*> cases = select_cases(suite, options.only);
  if (cases.empty())
    throw std::runtime_error(fmt::format("--only '{}' matches no case of {}", options.only,
                                         suite.path));
  SceneCache scenes;
  // Progress weights: each case's pixel-samples over its seeds.
  std::vector<long long> work;
  long long total = 0;
  for (const SuiteCase* c : cases) {
    work.push_back(progress_weight(scenes, c->scene, c->overrides) *
                   (long long)std::max<size_t>(1, c->seeds.size()));
    total += work.back();
  }
  size_t name_width = 0;
  for (const SuiteCase* c : cases) name_width = std::max(name_width, c->name.size());

  SuiteResult result;
  result.suite = suite.path;
  ProgressReporter progress(total, "regress", options.quiet);
  long long before = 0;  // the work of the cases before this one
  for (size_t i = 0; i < cases.size(); ++i) {
    result.cases.push_back(run_case(*cases[i], scenes, options.keep_images, {&progress, work[i]}));
    progress.clear_line();
    fmt::print(out, "{}\n", format_case_line(result.cases.back(), name_width));
    std::fflush(out);
    // What the renders did not move: a case that failed early, rounding.
    before += work[i];
    if (progress.work_done() < before) progress.update(before - progress.work_done());
  }
  progress.done();
  result.seconds = seconds_since(t0);
  return result;
}

std::string format_case_line(const CaseResult& c, size_t name_width) {
  std::string line = fmt::format("{:<5} {:<{}}", status_word(c.status), c.name, name_width);
  if (c.status == CaseStatus::Error) {
    // The message may run over several lines (a scene error's include chain): indent them.
    std::string message = c.message;
    for (size_t p = message.find('\n'); p != std::string::npos; p = message.find('\n', p + 1))
      message.insert(p + 1, "      ");
    return fmt::format("{}  {:.2f} s\n      {}", line, c.seconds, message);
  }
  std::vector<std::string> checks;
  for (const BoundCheck& b : c.checks) checks.push_back(format_check(b));
  if (checks.empty()) checks.push_back(fmt::format("PSNRp {:.2f} (no bounds)", c.metrics.psnr_p));
  const std::string runs = c.runs.size() > 1 ? fmt::format(", {} seeds", c.runs.size()) : "";
  return fmt::format("{}  {}  {:.2f} s, {:.4g} spp{}", line, fmt::join(checks, ", "), c.seconds,
                     c.spp, runs);
}

std::string format_summary(const SuiteResult& r) {
  return fmt::format("regress: {} cases, {} passed, {} failed, {} errors in {:.1f} s",
                     r.cases.size(), r.count(CaseStatus::Passed), r.count(CaseStatus::Failed),
                     r.count(CaseStatus::Error), r.seconds);
}

}  // namespace entropic
