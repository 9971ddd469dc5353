#include "regress/update_references.h"

#include <fmt/format.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "core/progress.h"
#include "image/metrics.h"
#include "regress/run_suite.h"
#include "regress/scene_cache.h"

namespace entropic {

namespace {

// One reference image and the cases that name it.
struct Reference {
  const SuiteCase* first = nullptr;
  std::vector<std::string> cases;
};

// "PSNRp 48.21 dB, mean bias +0.012% against the old one", or why there is nothing to compare.
std::string change_against_old(const std::string& path, const Image& fresh) {
  std::error_code ec;  // (the throwing form throws for a name the file system cannot take)
  if (!std::filesystem::exists(path, ec)) return "new";
  try {
    const Image old = read_image(path);
    if (old.width() != fresh.width() || old.height() != fresh.height())
      return fmt::format("replaces a {}x{} image", old.width(), old.height());
    const ImageMetrics m = compare_images(old, fresh);
    return fmt::format("against the old one PSNRp {:.2f} dB, RMSEp {:.3f}, mean bias {:+.4f}%",
                       m.psnr_p, m.rmse_p, 100 * m.mean_bias);
  } catch (const std::exception& e) {
    return fmt::format("replaces an unreadable image ({})", e.what());
  }
}

// Renders and writes one reference; its line.
std::string render_reference(const std::string& path, const Reference& r, SceneCache& scenes,
                             ProgressShare progress) {
  RenderedImage rendered =
      render_in_memory(scenes.get(r.first->scene), r.first->reference_overrides, progress);
  const std::string change = change_against_old(path, rendered.image);
  write_image(path, rendered.image);
  const double area = double(rendered.image.width()) * rendered.image.height();
  return fmt::format("reference {} ({}x{}, {:.4g} spp, {:.1f} s): {}; cases {}", path,
                     rendered.image.width(), rendered.image.height(),
                     double(rendered.stats.camera_samples) / area, rendered.stats.seconds, change,
                     fmt::join(r.cases, ", "));
}

}  // namespace

bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::strcmp(ci, "true") == 0;
}

int update_references(const Suite& suite, const std::string& only, bool quiet, std::FILE* out) {
  if (running_in_ci())
    throw std::runtime_error("--update-references refuses to run when CI=true: references are "
                             "made on a developer's machine and committed, never by CI");
  std::map<std::string, Reference> references;
  std::vector<std::string> order;
  for (const SuiteCase* c : select_cases(suite, only)) {
    Reference& r = references[c->reference];
    if (!r.first) {
      r.first = c;
      order.push_back(c->reference);
    } else if (!(r.first->reference_overrides == c->reference_overrides)) {
      throw_error(FileLoc{source_file(suite.path), c->line, 0},
                  "case '{}' renders reference '{}' with other settings than case '{}' (line {})",
                  c->name, c->reference, r.first->name, r.first->line);
    }
    r.cases.push_back(c->name);
  }
  if (order.empty())
    throw std::runtime_error(fmt::format("--only '{}' matches no case of {}", only, suite.path));

  SceneCache scenes;
  std::vector<long long> work;
  long long total = 0;
  for (const std::string& path : order) {
    const SuiteCase& c = *references[path].first;
    work.push_back(progress_weight(scenes, c.scene, c.reference_overrides));
    total += work.back();
  }
  ProgressReporter progress(total, "references", quiet);
  int failures = 0;
  long long before = 0;  // the work of the references before this one
  for (size_t i = 0; i < order.size(); ++i) {
    const Reference& r = references[order[i]];
    std::string line;
    try {
      line = r.first->renders_reference ? render_reference(order[i], r, scenes, {&progress, work[i]})
                                        : fmt::format("reference {}: left as it is: case '{}' "
                                                      "has no reference_render",
                                                      order[i], r.first->name);
    } catch (const std::exception& e) {
      ++failures;
      line = fmt::format("reference {}: not rendered: {}", order[i], e.what());
    }
    progress.clear_line();
    fmt::print(out, "{}\n", line);
    std::fflush(out);
    before += work[i];
    if (progress.work_done() < before) progress.update(before - progress.work_done());
  }
  progress.done();
  return failures;
}

}  // namespace entropic
