// Runs a suite's cases in-process, one after another, with progress over the whole suite.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "regress/results.h"
#include "regress/scene_cache.h"
#include "regress/suite.h"

namespace entropic {

struct RunSuiteOptions {
  std::string only;          // a shell pattern (fnmatch) on case names; empty: every case
  bool keep_images = false;  // keep renders and references in the results, for the report
  bool quiet = false;        // no progress on stderr
};

// The cases `only` selects, in suite order.
std::vector<const SuiteCase*> select_cases(const Suite& suite, const std::string& only);

// Renders and judges one case. A case whose reference is missing or unreadable, whose scene
// does not parse or whose settings the scene rejects ends as ERROR with the message.
// Its renders move `progress` by its share in all.
CaseResult run_case(const SuiteCase& c, SceneCache& scenes, bool keep_images,
                    ProgressShare progress = {});

// Runs the selected cases in order, printing each case's line to `out` as it ends and the
// progress, weighted by each case's pixel-samples, with an ETA to stderr.
SuiteResult run_suite(const Suite& suite, const RunSuiteOptions& options, std::FILE* out);

// "pass  name  PSNRp 35.42 >= 33.50, ...  1.23 s, 64 spp" with the name padded to name_width;
// an ERROR case's message follows on the next lines.
std::string format_case_line(const CaseResult& c, size_t name_width);
// "regress: 12 cases, 11 passed, 1 failed, 0 errors in 34.2 s"
std::string format_summary(const SuiteResult& result);

}  // namespace entropic
